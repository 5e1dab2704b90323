// Fixture of the size check (tools/check_sizes.py): with --max-function 4 the function Long
// (seven lines, with a brace in a string and in a comment) is over the limit, Short and the
// class body are not.
struct Holder {
  int Short() const { return 1; }
};

int Long(int x) {
  const char* brace = "{";  // {
  if (x > 0) {
    return brace[0];
  }
  return 0;
}
