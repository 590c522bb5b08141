#pragma once
// Typed errors for bad input, carrying where (file:line:column, key path) and what was expected,
// and the one-line message format of CONTRACTS.md §1.
#include <stdexcept>
#include <string>
#include <string_view>

namespace cloudlayer
{

/// Escapes bytes that are not printable UTF-8 as `\xNN` so that a message never echoes raw
/// control characters or invalid sequences. Valid multi-byte UTF-8 is kept; ASCII control
/// characters (including tab and newline) and DEL are escaped, as is every byte of an invalid
/// or truncated sequence, an overlong form, a surrogate or a code point above U+10FFFF.
std::string escapeForMessage(std::string_view text);

/// Offset of the first byte of `text` that is not part of a valid UTF-8 sequence (by the rules
/// above: overlong forms, surrogates and code points above U+10FFFF are invalid), or
/// std::string_view::npos when all of it is valid UTF-8. Control characters are valid UTF-8.
std::size_t findInvalidUtf8(std::string_view text);

/// Bad input from a file, a report or the command line. `what()` is the full one-line message:
/// `FILE:LINE:COL: error: KEY.PATH: expected ..., found ...` when a file location is known,
/// `error: ...` otherwise. Every part is escaped with escapeForMessage.
class InputError : public std::runtime_error
{
public:
  /// An error with no file location: `error: MESSAGE`.
  explicit InputError(std::string_view message);
  /// An error in a file: line and column count from 1 (0 when unknown; the message then omits
  /// them). `keyPath` may be empty.
  InputError(std::string_view file, int line, int column, std::string_view keyPath,
    std::string_view expected, std::string_view found);
  /// An error in a file whose message is not of the expected/found form (a syntax error):
  /// `FILE:LINE:COL: error: MESSAGE`.
  InputError(std::string_view file, int line, int column, std::string_view message);

  static std::string formatLine(std::string_view file, int line, int column,
    std::string_view keyPath, std::string_view expected, std::string_view found);
  /// `FILE:LINE:COL: error: MESSAGE` (line and column omitted when 0), escaped.
  static std::string formatLine(std::string_view file, int line, int column,
    std::string_view message);
};

/// A failure that is not the user's input: a rendering backend that cannot start, an I/O
/// error while writing results. Exit code 1 in sim_demo. `what()` is `error: MESSAGE`.
class RuntimeFailure : public std::runtime_error
{
public:
  explicit RuntimeFailure(std::string_view message);
};

} // namespace cloudlayer
