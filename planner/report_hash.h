// SHA-256 (FIPS 180-4) of a file's bytes, for the report's cover sheet: the scene a report was
// made from is named by its content, not only by its path.
#pragma once

#include <string>

namespace liftplan {

// The digest of `bytes` as 64 lowercase hex digits.
std::string Sha256Hex(const std::string& bytes);

// The digest of the file at `path`; false and a reason in `error` when it cannot be read.
bool Sha256File(const std::string& path, std::string& hex, std::string& error);

}  // namespace liftplan
