#include "uavnav/policy/checkpoint.h"

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "uavnav/core/atomic_file.h"
#include "uavnav/core/config_error.h"

namespace uavnav::policy {
namespace {

constexpr char kMagic[8] = {'U', 'A', 'V', 'N', 'A', 'V', 'C', 'K'};
constexpr size_t kHeaderSize = 8 + 4 + 8;
constexpr size_t kTrailerSize = 4;

std::array<uint32_t, 256> MakeCrcTable() {
  std::array<uint32_t, 256> table{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

}  // namespace

uint32_t Crc32(const void* data, size_t size) {
  static const std::array<uint32_t, 256> table = MakeCrcTable();
  const auto* p = static_cast<const unsigned char*>(data);
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) c = table[(c ^ p[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void BinaryWriter::PutBytes(const void* data, size_t size) {
  bytes_.append(static_cast<const char*>(data), size);
}

void BinaryWriter::PutString(const std::string& s) {
  PutI64(static_cast<int64_t>(s.size()));
  PutBytes(s.data(), s.size());
}

void BinaryWriter::PutFloats(const float* data, int64_t count) {
  PutI64(count);
  PutBytes(data, static_cast<size_t>(count) * sizeof(float));
}

void BinaryWriter::PutInts(const std::vector<int>& v) {
  PutI64(static_cast<int64_t>(v.size()));
  for (int x : v) PutI32(x);
}

void BinaryReader::Fail(const std::string& message) const {
  throw CheckpointError(core::EscapeControlCharacters(source_ + ": " + message));
}

void BinaryReader::GetBytes(void* data, size_t size) {
  if (size > remaining()) Fail("corrupt checkpoint: a field runs past the end of the payload");
  std::memcpy(data, bytes_->data() + position_, size);
  position_ += size;
}

std::string BinaryReader::GetString() {
  const int64_t n = GetI64();
  if (n < 0 || static_cast<uint64_t>(n) > remaining())
    Fail("corrupt checkpoint: bad string length");
  std::string s(bytes_->data() + position_, static_cast<size_t>(n));
  position_ += static_cast<size_t>(n);
  return s;
}

void BinaryReader::GetFloatsInto(float* data, int64_t expected, const std::string& what) {
  const int64_t n = GetI64();
  if (n != expected) {
    Fail(what + " has " + std::to_string(n) + " values in the file, expected " +
         std::to_string(expected));
  }
  GetBytes(data, static_cast<size_t>(n) * sizeof(float));
}

std::vector<int> BinaryReader::GetInts() {
  const int64_t n = GetI64();
  if (n < 0 || static_cast<uint64_t>(n) > remaining() / 4)
    Fail("corrupt checkpoint: bad list length");
  std::vector<int> v(static_cast<size_t>(n));
  for (int& x : v) x = GetI32();
  return v;
}

void WriteCheckpointFile(const std::string& path, const std::string& payload) {
  const uint32_t version = kCheckpointFormatVersion;
  const uint64_t length = payload.size();
  const uint32_t crc = Crc32(payload.data(), payload.size());
  std::string file;
  file.reserve(kHeaderSize + payload.size() + kTrailerSize);
  file.append(kMagic, 8);
  file.append(reinterpret_cast<const char*>(&version), 4);
  file.append(reinterpret_cast<const char*>(&length), 8);
  file.append(payload);
  file.append(reinterpret_cast<const char*>(&crc), 4);
  try {
    core::WriteFileAtomically(path, file);
  } catch (const core::ConfigError& e) {
    throw CheckpointError(e.what());
  }
}

std::string ReadCheckpointFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw CheckpointError(path + ": cannot open checkpoint file (missing or unreadable)");
  const std::streamoff file_size = in.tellg();
  in.seekg(0);
  if (file_size < static_cast<std::streamoff>(kHeaderSize + kTrailerSize)) {
    throw CheckpointError(path + ": truncated checkpoint (" + std::to_string(file_size) +
                          " bytes, shorter than the header)");
  }
  char magic[8];
  uint32_t version = 0;
  uint64_t length = 0;
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(&version), 4);
  in.read(reinterpret_cast<char*>(&length), 8);
  if (std::memcmp(magic, kMagic, 8) != 0) {
    throw CheckpointError(path + ": not a uavnav checkpoint (bad magic)");
  }
  if (version != kCheckpointFormatVersion) {
    throw CheckpointError(path + ": unsupported checkpoint format version " +
                          std::to_string(version) + " (this build reads version " +
                          std::to_string(kCheckpointFormatVersion) + ")");
  }
  // Validate the stored length against the real file size before allocating anything.
  const uint64_t available = static_cast<uint64_t>(file_size) - kHeaderSize - kTrailerSize;
  if (length != available) {
    throw CheckpointError(path + ": truncated or corrupt checkpoint (header says " +
                          std::to_string(length) + " payload bytes, file holds " +
                          std::to_string(available) + ")");
  }
  std::string payload(static_cast<size_t>(length), '\0');
  uint32_t stored_crc = 0;
  in.read(payload.data(), static_cast<std::streamsize>(length));
  in.read(reinterpret_cast<char*>(&stored_crc), 4);
  if (!in) throw CheckpointError(path + ": read error");
  if (Crc32(payload.data(), payload.size()) != stored_crc) {
    throw CheckpointError(path + ": checksum mismatch, the checkpoint is corrupt");
  }
  return payload;
}

}  // namespace uavnav::policy
