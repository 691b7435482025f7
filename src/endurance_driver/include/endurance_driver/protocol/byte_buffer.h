// Append-at-back / consume-at-front byte buffer used by the streaming framers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace endurance_driver {
namespace protocol {

/// Consuming from the front is O(1): the storage is compacted lazily, when the consumed head
/// is larger than the live tail, so a long stream costs amortised O(1) per byte.
class ByteBuffer {
 public:
  void append(const std::uint8_t* data, std::size_t n) {
    if (n == 0) {
      return;
    }
    if (head_ > 0 && head_ >= size()) {
      compact();
    }
    storage_.insert(storage_.end(), data, data + n);
  }
  const std::uint8_t* data() const { return storage_.data() + head_; }
  std::size_t size() const { return storage_.size() - head_; }
  bool empty() const { return size() == 0; }
  std::uint8_t operator[](std::size_t i) const { return storage_[head_ + i]; }
  void consume(std::size_t n) {
    head_ += (n > size()) ? size() : n;
    if (head_ == storage_.size()) {
      storage_.clear();
      head_ = 0;
    }
  }
  void clear() {
    storage_.clear();
    head_ = 0;
  }

 private:
  void compact() {
    const std::size_t live = size();
    if (live > 0) {
      std::memmove(storage_.data(), storage_.data() + head_, live);
    }
    storage_.resize(live);
    head_ = 0;
  }
  std::vector<std::uint8_t> storage_;
  std::size_t head_ = 0;
};

}  // namespace protocol
}  // namespace endurance_driver
