#include "generator/compile/content_hash.hpp"

#include <openssl/evp.h>

#include <dlfcn.h>

#include <fmt/format.h>

#include <fstream>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace recoverdyn::compile {

struct ContentHash::State {
  EVP_MD_CTX* context = nullptr;
};

ContentHash::ContentHash() : state_(std::make_unique<State>()) {
  state_->context = EVP_MD_CTX_new();
  if (!state_->context || EVP_DigestInit_ex(state_->context, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("robot cache: SHA-256 is not available");
}

ContentHash::~ContentHash() { EVP_MD_CTX_free(state_->context); }

void ContentHash::add(const std::string& label, const std::string& bytes) {
  const std::string head = fmt::format("{}:{}:", label, bytes.size());
  EVP_DigestUpdate(state_->context, head.data(), head.size());
  EVP_DigestUpdate(state_->context, bytes.data(), bytes.size());
}

std::string ContentHash::hex() {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(state_->context, digest, &length);
  std::string text;
  for (unsigned int i = 0; i < length; ++i) text += fmt::format("{:02x}", digest[i]);
  return text;
}

const std::string& generator_identity() {
  static std::once_flag once;
  static std::string identity;
  std::call_once(once, [] {
    Dl_info info{};
    ContentHash hash;
    // For code in the main program glibc names the file as it was invoked (argv[0]), which a
    // later chdir can make unreachable: /proc/self/exe is that file.
    std::string file = "/proc/self/exe";
    if (::dladdr(reinterpret_cast<void*>(&generator_identity), &info) && info.dli_fname && *info.dli_fname &&
        std::ifstream(info.dli_fname).good())
      file = info.dli_fname;
    {
      std::ifstream in(file, std::ios::binary);
      std::vector<char> buffer(1 << 20);
      std::string chunk;
      while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
        chunk.assign(buffer.data(), static_cast<std::size_t>(in.gcount()));
        hash.add("chunk", chunk);
      }
    }
    identity = hash.hex();
  });
  return identity;
}

}  // namespace recoverdyn::compile
