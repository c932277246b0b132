#pragma once
// CRC-32C (Castagnoli) as PROTOCOL.md specifies it: reflected polynomial 0x82F63B78,
// init and final XOR 0xFFFFFFFF. Table-driven so the control loop pays a few ns per byte.
#include <cstddef>
#include <cstdint>
#include <span>

namespace tweezers::hw::protocol {

std::uint32_t crc32c(std::span<const std::uint8_t> bytes) noexcept;

}  // namespace tweezers::hw::protocol
