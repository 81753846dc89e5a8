// SHA-256 (OpenSSL) over labelled byte strings, for the keys of the robot cache; and the
// identity of the generator that is running (the bytes of the file that holds this code).
#pragma once

#include <memory>
#include <string>

namespace recoverdyn::compile {

class ContentHash {
 public:
  ContentHash();
  ~ContentHash();
  ContentHash(const ContentHash&) = delete;
  ContentHash& operator=(const ContentHash&) = delete;
  // Adds `label`, the length of `bytes` and `bytes` (so that no two sequences of parts collide
  // by concatenation).
  void add(const std::string& label, const std::string& bytes);
  std::string hex();  // 64 hex digits; ends the hash

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// SHA-256 of the executable or shared library this function was linked into (found with
// dladdr), computed once per process: a rebuilt generator has another identity.
const std::string& generator_identity();

}  // namespace recoverdyn::compile
