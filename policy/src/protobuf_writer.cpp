#include "protobuf_writer.h"

#include <cstring>

#include "uavnav/core/demand.h"

namespace uavnav::policy::protobuf {

void MessageWriter::RawVarint(uint64_t value) {
  // Seven bits a byte, least significant group first; the high bit says "more follows".
  while (value >= 0x80) {
    bytes_.push_back(static_cast<char>((value & 0x7f) | 0x80));
    value >>= 7;
  }
  bytes_.push_back(static_cast<char>(value));
}

void MessageWriter::Key(int field, int wire_type) {
  UAVNAV_DEMAND(field >= 1 && field < (1 << 29), "protobuf field number out of range");
  RawVarint(static_cast<uint64_t>(field) << 3 | static_cast<uint64_t>(wire_type));
}

void MessageWriter::Varint(int field, int64_t value) {
  Key(field, 0);
  // int32/int64 negatives are sign-extended to 64 bits (not zigzag: that is sint32/sint64).
  RawVarint(static_cast<uint64_t>(value));
}

void MessageWriter::Bytes(int field, std::string_view bytes) {
  Key(field, 2);
  RawVarint(bytes.size());
  bytes_.append(bytes.data(), bytes.size());
}

std::string LittleEndianFloats(const float* values, size_t count) {
  std::string out(4 * count, '\0');
  for (size_t i = 0; i < count; ++i) {
    uint32_t bits;
    std::memcpy(&bits, &values[i], 4);
    for (int b = 0; b < 4; ++b) out[4 * i + b] = static_cast<char>((bits >> (8 * b)) & 0xff);
  }
  return out;
}

}  // namespace uavnav::policy::protobuf
