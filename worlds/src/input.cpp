#include "rpb/worlds/input.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

namespace rpb {
namespace {

// The length of the valid UTF-8 sequence at the start of `s` that encodes a printable code
// point (not C1 control), or 0.
std::size_t utf8_sequence(std::string_view s) {
  const auto b0 = static_cast<unsigned char>(s[0]);
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if (b0 >= 0xc2 && b0 <= 0xdf)
    n = 2, cp = b0 & 0x1f;
  else if (b0 >= 0xe0 && b0 <= 0xef)
    n = 3, cp = b0 & 0x0f;
  else if (b0 >= 0xf0 && b0 <= 0xf4)
    n = 4, cp = b0 & 0x07;
  else
    return 0;
  if (s.size() < n) return 0;
  for (std::size_t i = 1; i < n; ++i) {
    const auto b = static_cast<unsigned char>(s[i]);
    if ((b & 0xc0) != 0x80) return 0;
    cp = cp << 6 | (b & 0x3f);
  }
  const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
  if (overlong || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff) || (cp >= 0x80 && cp <= 0x9f)) return 0;
  return n;
}

// Closes a file descriptor when it goes out of scope.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Escapes `text` for one line; backslashes too when `escape_backslash`.
std::string escaped(std::string_view text, std::size_t max_bytes, bool escape_backslash) {
  const bool cut = text.size() > max_bytes;
  if (cut) text = text.substr(0, max_bytes);
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && (c != '\\' || !escape_backslash)) {
      out += static_cast<char>(c);
      ++i;
    } else if (c == '\\') {
      out += "\\\\", ++i;
    } else if (c == '\n') {
      out += "\\n", ++i;
    } else if (c == '\t') {
      out += "\\t", ++i;
    } else if (c == '\r') {
      out += "\\r", ++i;
    } else if (const std::size_t n = c >= 0x80 ? utf8_sequence(text.substr(i)) : 0; n > 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      out += fmt::format("\\x{:02x}", c);
      ++i;
    }
  }
  if (cut) out += "...";
  return out;
}

}  // namespace

std::string excerpt(std::string_view text, std::size_t max_bytes) { return escaped(text, max_bytes, true); }

std::string safe_line(std::string_view message, std::size_t max_bytes) {
  return escaped(message, max_bytes, false);
}

std::string quote_path(std::string_view path) { return excerpt(path, kPathExcerptBytes); }

std::string read_input_file(const std::string& path, std::size_t max_bytes, std::string_view what,
                            std::string_view magic) {
  const std::string name = quote_path(path);
  // O_NONBLOCK: opening a FIFO without a writer must not wait for one.
  Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
  if (file.fd < 0) throw InputError(fmt::format("{}: cannot read {}: {}", name, what, std::strerror(errno)));
  struct stat st {};
  if (::fstat(file.fd, &st) != 0)
    throw InputError(fmt::format("{}: cannot read {}: {}", name, what, std::strerror(errno)));
  if (S_ISDIR(st.st_mode)) throw InputError(fmt::format("{}: is a directory, not a {}", name, what));
  const auto too_large = [&] {
    return InputError(fmt::format("{}: the {} is larger than the {}-byte limit", name, what, max_bytes));
  };
  if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > max_bytes) throw too_large();
  const int flags = ::fcntl(file.fd, F_GETFL);
  if (flags >= 0) ::fcntl(file.fd, F_SETFL, flags & ~O_NONBLOCK);
  std::string text;
  char buffer[65536];
  for (;;) {
    const ::ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(fmt::format("{}: cannot read {}: {}", name, what, std::strerror(errno)));
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) throw too_large();
    text.append(buffer, static_cast<std::size_t>(n));
    const std::size_t head = std::min(text.size(), magic.size());
    if (text.compare(0, head, magic.substr(0, head)) != 0)
      throw InputError(fmt::format("{}: not a {}", name, what));
  }
  if (text.size() < magic.size()) throw InputError(fmt::format("{}: not a {}", name, what));
  return text;
}

}  // namespace rpb
