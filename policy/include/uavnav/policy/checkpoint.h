#pragma once
/**
 * @file
 * The checkpoint container: versioned, checksummed binary files written atomically.
 *
 * Layout: magic "UAVNAVCK" (8 bytes), format version (u32), payload length (u64), payload,
 * CRC-32 of the payload (u32). All integers little-endian. The payload is a sequence of typed
 * fields written with BinaryWriter and read back with BinaryReader, which checks every length
 * against the bytes that remain before it allocates anything.
 */

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavnav::policy {

/** Free-form string metadata stored in a checkpoint (e.g. hybrid's profile, observation type). */
using Metadata = std::map<std::string, std::string>;

/** A checkpoint that cannot be read or does not fit; the message names the file. */
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** Checkpoint format version written by this build (and the only one it reads). */
constexpr uint32_t kCheckpointFormatVersion = 1;

/** CRC-32 (IEEE 802.3, the zlib polynomial) of `size` bytes. */
uint32_t Crc32(const void* data, size_t size);

/** Serialises typed fields into a byte payload. */
class BinaryWriter {
 public:
  /** Appends raw bytes. */
  void PutBytes(const void* data, size_t size);
  /** Appends a u8. */
  void PutU8(uint8_t v) { PutBytes(&v, 1); }
  /** Appends a u32. */
  void PutU32(uint32_t v) { PutBytes(&v, 4); }
  /** Appends an i32. */
  void PutI32(int32_t v) { PutBytes(&v, 4); }
  /** Appends an i64. */
  void PutI64(int64_t v) { PutBytes(&v, 8); }
  /** Appends a double. */
  void PutF64(double v) { PutBytes(&v, 8); }
  /** Appends a length-prefixed string. */
  void PutString(const std::string& s);
  /** Appends a length-prefixed float array. */
  void PutFloats(const float* data, int64_t count);
  /** Appends a length-prefixed float vector. */
  void PutVector(const Eigen::VectorXf& v) { PutFloats(v.data(), v.size()); }
  /** Appends a length-prefixed list of ints. */
  void PutInts(const std::vector<int>& v);
  /** The payload so far. */
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

/** Reads typed fields from a payload; every read is bounds-checked. */
class BinaryReader {
 public:
  /** Reads from `bytes`; `source` (the file name) prefixes every error message. */
  BinaryReader(const std::string* bytes, std::string source)
      : bytes_(bytes), source_(std::move(source)) {}
  /** Copies `size` raw bytes. @throws CheckpointError past the end. */
  void GetBytes(void* data, size_t size);
  /** Reads a u8. */
  uint8_t GetU8() {
    uint8_t v;
    GetBytes(&v, 1);
    return v;
  }
  /** Reads a u32. */
  uint32_t GetU32() {
    uint32_t v;
    GetBytes(&v, 4);
    return v;
  }
  /** Reads an i32. */
  int32_t GetI32() {
    int32_t v;
    GetBytes(&v, 4);
    return v;
  }
  /** Reads an i64. */
  int64_t GetI64() {
    int64_t v;
    GetBytes(&v, 8);
    return v;
  }
  /** Reads a double. */
  double GetF64() {
    double v;
    GetBytes(&v, 8);
    return v;
  }
  /** Reads a length-prefixed string (length checked against the remaining bytes). */
  std::string GetString();
  /**
   * Reads a float array of exactly `expected` values into `data`.
   * @throws CheckpointError naming `what` when the stored count differs.
   */
  void GetFloatsInto(float* data, int64_t expected, const std::string& what);
  /** Reads a float vector of exactly v->size() values. */
  void GetVectorInto(Eigen::VectorXf* v, const std::string& what) {
    GetFloatsInto(v->data(), v->size(), what);
  }
  /** Reads a list of ints (count checked against the remaining bytes). */
  std::vector<int> GetInts();
  /** Bytes not read yet. */
  size_t remaining() const { return bytes_->size() - position_; }
  /** The file name used in messages. */
  const std::string& source() const { return source_; }
  /** Throws a CheckpointError "<source>: <message>". */
  [[noreturn]] void Fail(const std::string& message) const;

 private:
  const std::string* bytes_;
  std::string source_;
  size_t position_ = 0;
};

/**
 * Writes magic, version, length, `payload` and its CRC to `path` + ".tmp", flushes, then
 * renames it over `path` (so a reader never sees a half-written file).
 * @throws CheckpointError when the file cannot be written.
 */
void WriteCheckpointFile(const std::string& path, const std::string& payload);

/**
 * Reads and verifies a checkpoint file and returns its payload.
 * @throws CheckpointError naming the file when it is missing, too short, has a wrong magic,
 *         an unsupported version, a length that does not match the file size, or a bad CRC.
 */
std::string ReadCheckpointFile(const std::string& path);

}  // namespace uavnav::policy
