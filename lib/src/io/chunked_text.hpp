#pragma once
// Text of a result file formatted into a buffer that goes to a TextSink (output_folder.hpp) in
// pieces of about 1 MB: the result-file writers stream through it, so memory stays bounded
// whatever the number of rows, and the bytes are those of formatting the whole file at once.
// Private to rotor_io.
#include <fmt/format.h>

#include <cstddef>
#include <iterator>
#include <string_view>
#include <utility>

#include "rotor/io/output_folder.hpp"

namespace rotor {

class ChunkedText {
 public:
  explicit ChunkedText(const TextSink& sink) : sink_(sink) {}
  ChunkedText(const ChunkedText&) = delete;
  ChunkedText& operator=(const ChunkedText&) = delete;
  template <typename... Args>
  void print(fmt::format_string<Args...> format, Args&&... args) {
    fmt::format_to(std::back_inserter(buffer_), format, std::forward<Args>(args)...);
    if (buffer_.size() >= kChunk) flush();
  }

  // Hands the rest of the text to the sink. Call once, after the last print().
  void finish() { flush(); }

 private:
  static constexpr std::size_t kChunk = std::size_t{1} << 20;
  void flush() {
    sink_(std::string_view(buffer_.data(), buffer_.size()));
    buffer_.clear();
  }
  const TextSink& sink_;
  fmt::memory_buffer buffer_;
};

}  // namespace rotor
