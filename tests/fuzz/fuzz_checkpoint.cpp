// libFuzzer harness: the checkpoint decoder. Any input must be refused with
// shaken::io::IoError or decode to a checkpoint that re-encodes to the same bytes.
#include <cstdint>
#include <string_view>

#include "shaken/io/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const auto c = shaken::io::decode_checkpoint(bytes, "fuzz", "md/3", "fp");
    if (shaken::io::encode_checkpoint(c) != bytes) __builtin_trap();
    shaken::io::BinaryReader r(c.payload, "fuzz");
    (void)r.get_vector<double>();  // payload readers must refuse, not overrun
  } catch (const shaken::io::IoError&) {
  }
  return 0;
}
