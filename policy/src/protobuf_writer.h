#pragma once
// Private (not installed): the Protocol Buffers wire format, as much of it as the ONNX export
// needs. A message is the concatenation of its fields; each field is a key varint
// (field_number << 3 | wire_type) and a payload: wire type 0 a varint, wire type 2 a varint
// length and that many bytes (strings, bytes, packed repeated scalars, embedded messages).
// Spec: https://protobuf.dev/programming-guides/encoding/ (proto2 and proto3 encode alike).
// A field left unset is simply not written, which is how proto2's optional fields are absent;
// a repeated scalar is written as one field per element (proto2's unpacked default, which every
// parser reads; onnx.proto is proto2).

#include <cstdint>
#include <string>
#include <string_view>

namespace uavnav::policy::protobuf {

/** Appends the fields of one message; bytes() is its encoding (an embedded message's payload). */
class MessageWriter {
 public:
  /** An int32, int64, uint64, bool or enum field (wire type 0; negative values take 10 bytes). */
  void Varint(int field, int64_t value);
  /** A string or bytes field (wire type 2). */
  void Bytes(int field, std::string_view bytes);
  /** An embedded message field (wire type 2): the bytes of another MessageWriter. */
  void Message(int field, const MessageWriter& message) { Bytes(field, message.bytes_); }

  /** The message's bytes so far. */
  const std::string& bytes() const { return bytes_; }

 private:
  void Key(int field, int wire_type);
  void RawVarint(uint64_t value);
  std::string bytes_;
};

/** The little-endian IEEE 754 bytes of `values` (ONNX TensorProto.raw_data of a float tensor). */
std::string LittleEndianFloats(const float* values, size_t count);

}  // namespace uavnav::policy::protobuf
