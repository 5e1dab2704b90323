// A small streaming JSON writer with deterministic output: keys in the order written, numbers
// printed with the shortest text that reads back to the same double, never NaN or infinity.
#pragma once

#include <string>
#include <vector>

namespace liftplan {

class JsonWriter {
 public:
  explicit JsonWriter(bool pretty = true) : pretty_(pretty) {}

  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(const std::string& key);
  JsonWriter& String(const std::string& value);
  // A non-finite value is written as null: results never carry a NaN (solvers report failure).
  JsonWriter& Number(double value);
  JsonWriter& Int(long long value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();

  const std::string& str() const { return out_; }

 private:
  void BeforeValue();
  void Escape(const std::string& value);
  void Newline();

  bool pretty_;
  std::string out_;
  struct Level {
    bool array;
    int count;
  };
  std::vector<Level> stack_;
  bool after_key_ = false;
};

// Shortest decimal text that round-trips to `value` ("0.1", "160000", "1e-09").
std::string ShortestDouble(double value);

}  // namespace liftplan
