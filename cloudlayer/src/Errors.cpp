#include "cloudlayer/Errors.h"

#include <cstdint>
#include <cstdio>

namespace cloudlayer
{

namespace
{
void appendHex(std::string& out, unsigned char byte)
{
  char buffer[5];
  std::snprintf(buffer, sizeof buffer, "\\x%02x", byte);
  out += buffer;
}

// Length of the valid UTF-8 sequence starting at text[i] (2..4), or 0 if it is not one.
std::size_t validSequenceLength(std::string_view text, std::size_t i)
{
  const auto b0 = static_cast<unsigned char>(text[i]);
  std::size_t length = 0;
  std::uint32_t codePoint = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF)
  {
    length = 2;
    codePoint = b0 & 0x1Fu;
  }
  else if (b0 >= 0xE0 && b0 <= 0xEF)
  {
    length = 3;
    codePoint = b0 & 0x0Fu;
  }
  else if (b0 >= 0xF0 && b0 <= 0xF4)
  {
    length = 4;
    codePoint = b0 & 0x07u;
  }
  else
  {
    return 0;
  }
  if (i + length > text.size())
  {
    return 0;
  }
  for (std::size_t k = 1; k < length; ++k)
  {
    const auto b = static_cast<unsigned char>(text[i + k]);
    if ((b & 0xC0u) != 0x80u)
    {
      return 0;
    }
    codePoint = (codePoint << 6) | (b & 0x3Fu);
  }
  const bool overlong = (length == 3 && codePoint < 0x800) || (length == 4 && codePoint < 0x10000);
  const bool surrogate = codePoint >= 0xD800 && codePoint <= 0xDFFF;
  if (overlong || surrogate || codePoint > 0x10FFFF)
  {
    return 0;
  }
  return length;
}
} // namespace

std::size_t findInvalidUtf8(std::string_view text)
{
  for (std::size_t i = 0; i < text.size();)
  {
    if (static_cast<unsigned char>(text[i]) < 0x80)
    {
      ++i;
      continue;
    }
    const std::size_t length = validSequenceLength(text, i);
    if (length == 0)
    {
      return i;
    }
    i += length;
  }
  return std::string_view::npos;
}

std::string escapeForMessage(std::string_view text)
{
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();)
  {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte >= 0x20 && byte < 0x7F)
    {
      out += static_cast<char>(byte);
      ++i;
      continue;
    }
    if (byte >= 0x80)
    {
      if (const std::size_t length = validSequenceLength(text, i); length > 0)
      {
        out.append(text.substr(i, length));
        i += length;
        continue;
      }
    }
    appendHex(out, byte);
    ++i;
  }
  return out;
}

InputError::InputError(std::string_view message)
  : std::runtime_error("error: " + escapeForMessage(message))
{
}

InputError::InputError(std::string_view file, int line, int column, std::string_view keyPath,
  std::string_view expected, std::string_view found)
  : std::runtime_error(formatLine(file, line, column, keyPath, expected, found))
{
}

InputError::InputError(std::string_view file, int line, int column, std::string_view message)
  : std::runtime_error(formatLine(file, line, column, message))
{
}

namespace
{
std::string locationPrefix(std::string_view file, int line, int column)
{
  std::string out = escapeForMessage(file);
  if (line > 0)
  {
    out += ':' + std::to_string(line);
    if (column > 0)
    {
      out += ':' + std::to_string(column);
    }
  }
  return out + ": error: ";
}
} // namespace

std::string InputError::formatLine(std::string_view file, int line, int column,
  std::string_view message)
{
  return locationPrefix(file, line, column) + escapeForMessage(message);
}

std::string InputError::formatLine(std::string_view file, int line, int column,
  std::string_view keyPath, std::string_view expected, std::string_view found)
{
  std::string out = locationPrefix(file, line, column);
  if (!keyPath.empty())
  {
    out += escapeForMessage(keyPath) + ": ";
  }
  out += "expected " + escapeForMessage(expected) + ", found " + escapeForMessage(found);
  return out;
}

RuntimeFailure::RuntimeFailure(std::string_view message)
  : std::runtime_error("error: " + escapeForMessage(message))
{
}

} // namespace cloudlayer
