#pragma once
// What every fuzz target checks of an InputError: one line that says `error: `, nothing
// unprintable (CONTRACTS.md §1: bytes that are not printable UTF-8 are escaped, never echoed
// raw). A violation aborts, which libFuzzer reports as a crash with the input that caused it.
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "cloudlayer/Errors.h"

inline void checkMessage(std::string_view message)
{
  bool printable = cloudlayer::findInvalidUtf8(message) == std::string_view::npos;
  for (const char c : message)
  {
    const auto byte = static_cast<unsigned char>(c);
    printable = printable && byte >= 0x20 && byte != 0x7f;
  }
  if (!printable || message.find("error: ") == std::string_view::npos)
  {
    std::fprintf(stderr, "bad message: not one printable line with 'error: '\n");
    std::abort();
  }
}
