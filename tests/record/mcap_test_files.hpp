#pragma once
// Test helpers for MCAP files as bytes: whole-file read and write, and the top-level
// records' spans (to corrupt a chosen record).
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace tweezers::test {

inline std::vector<char> slurp(const std::string& path) {
  std::vector<char> out;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return out;
  char buf[65536];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out.insert(out.end(), buf, buf + n);
  std::fclose(f);
  return out;
}

inline std::string read_text(const std::string& path) {
  const std::vector<char> b = slurp(path);
  return {b.begin(), b.end()};
}

inline void spit(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::uint64_t le_at(const std::vector<char>& b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) {
    v |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(b[at + static_cast<std::size_t>(i)]))
         << (8 * i);
  }
  return v;
}

inline void put_le(std::vector<char>& b, std::size_t at, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<char>(v >> (8 * i));
}

// One top-level record: its opcode, where it starts (its opcode byte) and its content length.
struct Span {
  std::uint8_t op = 0;
  std::size_t at = 0;
  std::uint64_t len = 0;
  std::size_t content() const { return at + 9; }
};

// The top-level records between the leading magic and the Footer.
inline std::vector<Span> spans(const std::vector<char>& b) {
  std::vector<Span> out;
  std::size_t at = 8;
  while (at + 9 <= b.size()) {
    Span s{static_cast<std::uint8_t>(b[at]), at, le_at(b, at + 1, 8)};
    out.push_back(s);
    if (s.op == 0x02 || s.len > b.size() - at - 9) break;  // the Footer, or cut short
    at += 9 + static_cast<std::size_t>(s.len);
  }
  return out;
}

inline const Span* first(const std::vector<Span>& s, std::uint8_t op) {
  for (const auto& x : s) {
    if (x.op == op) return &x;
  }
  return nullptr;
}

}  // namespace tweezers::test
