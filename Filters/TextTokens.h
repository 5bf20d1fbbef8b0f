// TextTokens: the whitespace-separated tokens of a line, and numbers parsed from them, for the text
// mesh readers (OFF, OBJ). Numbers go through std::from_chars: correctly rounded like a stream, but
// without a stream and its locale per token (which made reading armadillo's 26K vertices take a
// quarter of a second, a 288K-vertex OBJ 2.5 s).
#ifndef tqm_TextTokens_h
#define tqm_TextTokens_h

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace tqm
{

/// The next token of `line` at or after `position`, which moves past it; false when none is left.
inline bool nextToken(std::string_view line, std::size_t& position, std::string_view& token)
{
  constexpr std::string_view space = " \t\r\f\v\n";
  const std::size_t begin = line.find_first_not_of(space, position);
  if (begin == std::string_view::npos)
  {
    position = line.size();
    return false;
  }
  const std::size_t end = std::min(line.find_first_of(space, begin), line.size());
  token = line.substr(begin, end - begin);
  position = end;
  return true;
}

/// `token` as a number: the whole token, finite, a leading '+' allowed (as a stream reads it;
/// "nan" and "inf" a stream does not read either).
template<typename T>
bool parseNumber(std::string_view token, T& value)
{
  if (token.size() > 1 && token[0] == '+' && token[1] != '-')
  {
    token.remove_prefix(1);
  }
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size())
  {
    return false;
  }
  if constexpr (std::is_floating_point_v<T>)
  {
    return std::isfinite(value);
  }
  return true;
}

} // namespace tqm

#endif
