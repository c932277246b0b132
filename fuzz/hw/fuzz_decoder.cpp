// libFuzzer target for the datagram decoder (hw/protocol/codec.hpp): any bytes must be
// rejected or decoded without a crash, leak or undefined behaviour, and whatever
// decodes must re-encode to exactly the same bytes (the decoder accepts nothing the
// encoder would not write).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "hw/protocol/codec.hpp"

namespace p = tweezers::hw::protocol;

template <class Msg>
static void round_trip(std::span<const std::uint8_t> in) {
  Msg msg;
  if (p::decode(in, msg) != p::DecodeError::kOk) return;
  std::uint8_t out[p::kMaxDatagramSize];
  const std::size_t n = p::encode(msg, out);
  if (n != in.size() || std::memcmp(out, in.data(), n) != 0) __builtin_trap();
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> in(data, size);
  round_trip<p::CommandDatagram>(in);
  round_trip<p::StateDatagram>(in);
  return 0;
}
