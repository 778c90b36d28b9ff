// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMocapText_h
#define pxMocapText_h

// Private helpers of the text readers (TRC, CSV, BVH): line splitting and number parsing.

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace parallax
{
namespace mocaptext
{
/** Lines of text without their "\n" / "\r\n" endings. */
inline std::vector<std::string_view> lines(std::string_view text)
{
  std::vector<std::string_view> out;
  std::size_t begin = 0;
  while (begin < text.size())
  {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos)
    {
      end = text.size();
    }
    std::size_t stop = end;
    if (stop > begin && text[stop - 1] == '\r')
    {
      --stop;
    }
    out.push_back(text.substr(begin, stop - begin));
    begin = end + 1;
  }
  return out;
}

inline std::string_view trim(std::string_view s)
{
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
  {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
  {
    s.remove_suffix(1);
  }
  return s;
}

/** Split at every separator (empty fields kept). */
inline std::vector<std::string_view> split(std::string_view s, char separator)
{
  std::vector<std::string_view> out;
  std::size_t begin = 0;
  while (true)
  {
    const std::size_t end = s.find(separator, begin);
    if (end == std::string_view::npos)
    {
      out.push_back(s.substr(begin));
      return out;
    }
    out.push_back(s.substr(begin, end - begin));
    begin = end + 1;
  }
}

/** Split at runs of blanks and tabs (no empty fields). */
inline std::vector<std::string_view> words(std::string_view s)
{
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size())
  {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r'))
    {
      ++i;
    }
    const std::size_t begin = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\r')
    {
      ++i;
    }
    if (i > begin)
    {
      out.push_back(s.substr(begin, i - begin));
    }
  }
  return out;
}

/** Parse a whole field as a number (surrounding blanks allowed); false if it is not one. */
template<typename T>
inline bool parse(std::string_view s, T& value)
{
  s = trim(s);
  if (s.empty())
  {
    return false;
  }
  if (s.front() == '+')
  {
    s.remove_prefix(1);
  }
  const auto result = std::from_chars(s.data(), s.data() + s.size(), value);
  return result.ec == std::errc() && result.ptr == s.data() + s.size();
}
} // namespace mocaptext
} // namespace parallax

#endif
