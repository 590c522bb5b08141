#include "cloudlayer/ParticleFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{

// The format is described in docs/particle-format.md; keep the two in step.
constexpr std::string_view MAGIC = "cloudlayer-particles";
constexpr std::string_view VERSION = "1";
constexpr std::string_view CSV_HEADER = "x,y,z,radius,tau,albedo";
constexpr std::string_view CSV_HEADER_COLOUR = "x,y,z,radius,tau,albedo,r,g,b";
constexpr std::string_view UTF8_BOM = "\xEF\xBB\xBF";
constexpr std::string_view EXPECTED_START =
  "'cloudlayer-particles 1' or the CSV header 'x,y,z,radius,tau,albedo'";
constexpr std::string_view COLUMN_LIST = "x, y, z, radius, tau, albedo, r, g, b";
constexpr std::size_t FOUND_MAX_BYTES = 40;

enum Column
{
  COLUMN_X,
  COLUMN_Y,
  COLUMN_Z,
  COLUMN_RADIUS,
  COLUMN_TAU,
  COLUMN_ALBEDO,
  COLUMN_R,
  COLUMN_G,
  COLUMN_B,
  COLUMN_COUNT
};

constexpr std::string_view
  COLUMN_NAMES[COLUMN_COUNT] = { "x", "y", "z", "radius", "tau", "albedo", "r", "g", "b" };

struct Field
{
  std::string_view text;
  int column = 0; ///< from 1, in bytes
};

bool isBlank(char c)
{
  return c == ' ' || c == '\t';
}

// `text` in quotes, cut to a readable length at a UTF-8 character boundary.
std::string quoted(std::string_view text)
{
  if (text.size() <= FOUND_MAX_BYTES)
  {
    return "'" + std::string(text) + "'";
  }
  std::size_t cut = FOUND_MAX_BYTES;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0u) == 0x80u)
  {
    --cut;
  }
  return "'" + std::string(text.substr(0, cut)) + "...'";
}

class Parser
{
public:
  Parser(std::string_view text, std::string_view fileName)
    : mText(text)
    , mFile(fileName)
  {
  }

  Particles parse();

private:
  /// The next line without its end (LF, CRLF); false at the end of the text.
  bool nextLine(std::string_view& line)
  {
    if (mPos >= mText.size())
    {
      return false;
    }
    const std::size_t end = mText.find('\n', mPos);
    const std::size_t stop = end == std::string_view::npos ? mText.size() : end;
    line = mText.substr(mPos, stop - mPos);
    if (!line.empty() && line.back() == '\r')
    {
      line.remove_suffix(1);
    }
    mPos = end == std::string_view::npos ? mText.size() : end + 1;
    ++mLine;
    return true;
  }

  [[noreturn]] void fail(int column,
    std::string_view key,
    std::string_view expected,
    std::string_view found) const
  {
    throw InputError(mFile, mLine, column, key, expected, found);
  }

  /// Splits a line into fields: separated by blanks and at most one comma, ended by the end of
  /// the line or a '#'. Fills at most `max` fields and returns how many the line has (so that
  /// a line with too many is reported with its count).
  std::size_t split(std::string_view line, Field* fields, std::size_t max, bool row) const;
  /// The name of the column in field `index` of a row ("" before the header is read).
  std::string_view keyOfField(std::size_t index) const;

  void parseHeader(std::string_view line);
  void parseRow(std::string_view line, Particles& particles);

  std::string_view mText;
  std::string_view mFile;
  std::size_t mPos = 0;
  int mLine = 0;
  std::size_t mColumnCount = 0;
  int mColumnOf[COLUMN_COUNT] = {}; ///< index of the field holding each column, -1 if none
  bool mHasColour = false;
};

std::string_view Parser::keyOfField(std::size_t index) const
{
  for (std::size_t c = 0; c < COLUMN_COUNT; ++c)
  {
    if (mColumnOf[c] >= 0 && std::size_t(mColumnOf[c]) == index)
    {
      return COLUMN_NAMES[c];
    }
  }
  return {};
}

std::size_t Parser::split(std::string_view line, Field* fields, std::size_t max, bool row) const
{
  std::size_t count = 0;
  std::size_t i = 0;
  bool afterComma = true; // a leading comma is an empty first field
  bool first = true;
  const std::size_t n = line.size();
  for (;;)
  {
    while (i < n && isBlank(line[i]))
    {
      ++i;
    }
    if (i >= n || line[i] == '#')
    {
      if (!first && afterComma)
      {
        fail(int(i) + 1,
          row ? keyOfField(count) : std::string_view(),
          "a field after ','",
          "the end of the line");
      }
      return count;
    }
    if (line[i] == ',')
    {
      if (afterComma)
      {
        fail(int(i) + 1,
          row ? keyOfField(count) : std::string_view(),
          row ? "a number" : "a name",
          "','");
      }
      afterComma = true;
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < n && !isBlank(line[i]) && line[i] != ',' && line[i] != '#')
    {
      ++i;
    }
    if (count < max)
    {
      fields[count] = Field{ line.substr(start, i - start), int(start) + 1 };
    }
    ++count;
    afterComma = false;
    first = false;
  }
}

// Strictly a decimal number that fills the field: [+|-] digits [. digits] [e [+|-] digits],
// or nan / inf (reported as not finite by the caller). A float, correctly rounded; a value
// that underflows float rounds to 0 (or a subnormal), one beyond float's range fails.
enum class NumberStatus
{
  Ok,
  NotANumber,
  OutOfRange,
};

NumberStatus parseFloat(std::string_view text, float& value)
{
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin < end && *begin == '+' && begin + 1 < end && begin[1] != '-')
  {
    ++begin; // from_chars takes no '+'
  }
  const auto result = std::from_chars(begin, end, value, std::chars_format::general);
  if (result.ptr != end || begin == end)
  {
    return NumberStatus::NotANumber;
  }
  if (result.ec == std::errc::result_out_of_range)
  {
    double wide = 0.0;
    const auto again = std::from_chars(begin, end, wide, std::chars_format::general);
    if (again.ec == std::errc() && again.ptr == end &&
        std::abs(wide) < double(std::numeric_limits<float>::min()))
    {
      value = static_cast<float>(wide);
      return NumberStatus::Ok;
    }
    return NumberStatus::OutOfRange;
  }
  if (result.ec != std::errc())
  {
    return NumberStatus::NotANumber;
  }
  return NumberStatus::Ok;
}

void Parser::parseHeader(std::string_view line)
{
  Field fields[COLUMN_COUNT + 1];
  const std::size_t count = split(line, fields, COLUMN_COUNT + 1, false);
  std::fill(std::begin(mColumnOf), std::end(mColumnOf), -1);
  for (std::size_t i = 0; i < std::min(count, std::size_t(COLUMN_COUNT + 1)); ++i)
  {
    const Field& f = fields[i];
    const auto* name = std::find(std::begin(COLUMN_NAMES), std::end(COLUMN_NAMES), f.text);
    if (name == std::end(COLUMN_NAMES))
    {
      fail(f.column, "header", "a column name (" + std::string(COLUMN_LIST) + ")", quoted(f.text));
    }
    const auto c = std::size_t(name - std::begin(COLUMN_NAMES));
    if (mColumnOf[c] >= 0)
    {
      fail(f.column, "header", "each column once", quoted(f.text) + " again");
    }
    mColumnOf[c] = int(i);
  }
  for (std::size_t c = 0; c < COLUMN_R; ++c)
  {
    if (mColumnOf[c] < 0)
    {
      fail(1,
        "header",
        "the columns x, y, z, radius, tau and albedo",
        "no " + quoted(COLUMN_NAMES[c]));
    }
  }
  const int colours =
    (mColumnOf[COLUMN_R] >= 0) + (mColumnOf[COLUMN_G] >= 0) + (mColumnOf[COLUMN_B] >= 0);
  if (colours != 0 && colours != 3)
  {
    for (std::size_t c = COLUMN_R; c < COLUMN_COUNT; ++c)
    {
      if (mColumnOf[c] < 0)
      {
        fail(
          1, "header", "the colour columns r, g and b together", "no " + quoted(COLUMN_NAMES[c]));
      }
    }
  }
  mHasColour = colours == 3;
  mColumnCount = count;
}

void Parser::parseRow(std::string_view line, Particles& particles)
{
  Field fields[COLUMN_COUNT + 1];
  const std::size_t count = split(line, fields, COLUMN_COUNT + 1, true);
  if (count == 0)
  {
    return; // blank or comment
  }
  if (count != mColumnCount)
  {
    std::string expected = "fields (";
    for (std::size_t i = 0; i < mColumnCount; ++i)
    {
      expected += (i > 0 ? " " : "") + std::string(keyOfField(i));
    }
    expected = std::to_string(mColumnCount) + " " + expected + ")";
    const int column = count > mColumnCount
                         ? fields[mColumnCount].column
                         : fields[count - 1].column + int(fields[count - 1].text.size());
    fail(column, {}, expected, std::to_string(count));
  }
  float values[COLUMN_COUNT] = { 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f };
  for (std::size_t c = 0; c < COLUMN_COUNT; ++c)
  {
    if (mColumnOf[c] < 0)
    {
      continue;
    }
    const Field& f = fields[mColumnOf[c]];
    const std::string_view key = COLUMN_NAMES[c];
    float v = 0.0f;
    switch (parseFloat(f.text, v))
    {
      case NumberStatus::NotANumber:
        fail(f.column, key, "a number", quoted(f.text));
      case NumberStatus::OutOfRange:
        fail(f.column, key, "a number within the range of a 32-bit float", f.text);
      case NumberStatus::Ok:
        break;
    }
    if (!std::isfinite(v))
    {
      fail(f.column, key, "a finite number", f.text);
    }
    if (c == COLUMN_RADIUS && !(v > 0.0f))
    {
      fail(f.column, key, "a number > 0 (metres)", f.text);
    }
    if (c == COLUMN_TAU && !(v >= 0.0f))
    {
      fail(f.column, key, "a number >= 0", f.text);
    }
    if ((c == COLUMN_ALBEDO || c >= COLUMN_R) && !(v >= 0.0f && v <= 1.0f))
    {
      fail(f.column, key, "a number in [0, 1]", f.text);
    }
    values[c] = v;
  }
  particles.centre.emplace_back(values[COLUMN_X], values[COLUMN_Y], values[COLUMN_Z]);
  particles.radiusM.push_back(values[COLUMN_RADIUS]);
  particles.tau.push_back(values[COLUMN_TAU]);
  particles.albedo.push_back(values[COLUMN_ALBEDO]);
  particles.colour.emplace_back(values[COLUMN_R], values[COLUMN_G], values[COLUMN_B]);
}

Particles Parser::parse()
{
  if (mText.substr(0, UTF8_BOM.size()) == UTF8_BOM)
  {
    mText.remove_prefix(UTF8_BOM.size());
  }
  std::string_view line;
  if (mText.find_first_not_of(" \t\r\n") == std::string_view::npos)
  {
    mLine = 1;
    fail(1, {}, "a particle file (" + std::string(EXPECTED_START) + ")", "an empty file");
  }
  nextLine(line);
  std::string_view trimmed = line;
  while (!trimmed.empty() && isBlank(trimmed.back()))
  {
    trimmed.remove_suffix(1);
  }
  if (trimmed == CSV_HEADER || trimmed == CSV_HEADER_COLOUR)
  {
    // The CSV of CONTRACTS.md §9: its header is the column list.
    parseHeader(trimmed);
  }
  else
  {
    const bool magic =
      line.substr(0, MAGIC.size()) == MAGIC &&
      (line.size() == MAGIC.size() || isBlank(line[MAGIC.size()]) || line[MAGIC.size()] == '#');
    if (!magic)
    {
      fail(1, {}, EXPECTED_START, quoted(line));
    }
    Field fields[3];
    const std::size_t count = split(line, fields, 3, false);
    if (count < 2)
    {
      fail(int(line.size()) + 1, "version", VERSION, "the end of the line");
    }
    if (fields[1].text != VERSION)
    {
      fail(fields[1].column, "version", VERSION, quoted(fields[1].text));
    }
    if (count > 2)
    {
      fail(fields[2].column,
        {},
        "the end of the line after 'cloudlayer-particles 1'",
        quoted(fields[2].text));
    }
    bool haveHeader = false;
    while (!haveHeader && nextLine(line))
    {
      Field probe[1];
      if (split(line, probe, 1, false) > 0)
      {
        parseHeader(line);
        haveHeader = true;
      }
    }
    if (!haveHeader)
    {
      ++mLine;
      fail(1,
        {},
        "a header line of column names (x y z radius tau albedo, optionally r g b)",
        "the end of the file");
    }
  }
  Particles particles;
  const auto rest = mText.substr(mPos);
  particles.reserve(std::size_t(std::count(rest.begin(), rest.end(), '\n')) + 1);
  while (nextLine(line))
  {
    parseRow(line, particles);
  }
  return particles;
}

char* writeFloat(char* out, char* end, float v)
{
  // Shortest text that reads back as the same float.
  return std::to_chars(out, end, v).ptr;
}

} // namespace

Particles parseParticleText(std::string_view text, std::string_view fileName)
{
  return Parser(text, fileName).parse();
}

Particles loadParticleFile(const std::filesystem::path& path)
{
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
  {
    throw InputError(name + ": cannot open particle file");
  }
  std::FILE* file = std::fopen(name.c_str(), "rb");
  if (file == nullptr)
  {
    throw InputError(name + ": cannot open particle file");
  }
  std::string text;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0)
  {
    text.append(buffer, got);
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed)
  {
    throw InputError(name + ": cannot read particle file");
  }
  return parseParticleText(text, name);
}

std::string formatParticleText(const Particles& particles)
{
  validateParticles(particles);
  const std::size_t n = particles.size();
  const bool colour = std::any_of(particles.colour.begin(),
    particles.colour.end(),
    [](const glm::vec3& c) { return !(c.x == 1.0f && c.y == 1.0f && c.z == 1.0f); });
  std::string out;
  out += MAGIC;
  out += ' ';
  out += VERSION;
  out += "\n# cloudlayer particle file (docs/particle-format.md), " + std::to_string(n) +
         " particles.\n"
         "# x y z: centre (metres, cloud frame, z up); radius: metres (Gaussian s = radius / 2);\n"
         "# tau: optical depth through the centre; albedo: single-scattering albedo";
  out += colour ? "; r g b: colour.\n" : ".\n";
  out += colour ? "x y z radius tau albedo r g b\n" : "x y z radius tau albedo\n";
  out.reserve(out.size() + n * (colour ? 80 : 56));
  const int count = colour ? 9 : 6;
  // At most 15 bytes per float ("-1.17549435e-38") and a separator.
  char line[9 * 16];
  for (std::size_t i = 0; i < n; ++i)
  {
    const float values[9] = { particles.centre[i].x,
      particles.centre[i].y,
      particles.centre[i].z,
      particles.radiusM[i],
      particles.tau[i],
      particles.albedo[i],
      particles.colour[i].x,
      particles.colour[i].y,
      particles.colour[i].z };
    char* p = line;
    for (int k = 0; k < count; ++k)
    {
      p = writeFloat(p, line + sizeof line, values[k]);
      *p++ = k + 1 < count ? ' ' : '\n';
    }
    out.append(line, std::size_t(p - line));
  }
  return out;
}

void saveParticleFile(const Particles& particles, const std::filesystem::path& path)
{
  const std::string text = formatParticleText(particles);
  const std::string name = path.string();
  std::FILE* file = std::fopen(name.c_str(), "wb");
  if (file == nullptr)
  {
    throw RuntimeFailure(name + ": cannot write particle file");
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed)
  {
    std::error_code ec;
    std::filesystem::remove(path, ec); // never leave a partial file behind
    throw RuntimeFailure(name + ": cannot write particle file");
  }
}

} // namespace cloudlayer
