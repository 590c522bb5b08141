#include "cloudlayer/PfmFile.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

void writePfm(const LinearImage& image, const std::filesystem::path& path)
{
  std::ofstream out(path, std::ios::binary);
  out << "PF\n" << image.width << " " << image.height << "\n-1.0\n";
  static_assert(std::endian::native == std::endian::little, "PFM writer assumes little-endian");
  out.write(reinterpret_cast<const char*>(image.rgb.data()),
    std::streamsize(image.rgb.size() * sizeof(float)));
  out.close();
  if (!out)
  {
    throw RuntimeFailure("cannot write " + path.string());
  }
}

LinearImage readPfm(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw InputError(path.string() + ": cannot open PFM file");
  }
  std::string magic;
  LinearImage image;
  double scale = 0.0;
  in >> magic >> image.width >> image.height >> scale;
  in.get(); // the single whitespace after the header
  if (!in || magic != "PF" || !(image.width > 0 && image.height > 0 && image.width <= 65536 &&
                                image.height <= 65536) ||
    !(scale != 0.0))
  {
    throw InputError(path.string() + ": expected an RGB PFM header 'PF W H SCALE'");
  }
  image.rgb.resize(std::size_t(image.width) * std::size_t(image.height) * 3);
  in.read(reinterpret_cast<char*>(image.rgb.data()), std::streamsize(image.rgb.size() * sizeof(float)));
  if (!in)
  {
    throw InputError(path.string() + ": PFM file shorter than its " + std::to_string(image.width) +
      "x" + std::to_string(image.height) + " header says");
  }
  const bool fileLittle = scale < 0.0;
  if (fileLittle != (std::endian::native == std::endian::little))
  {
    for (float& v : image.rgb)
    {
      std::uint32_t bits = 0;
      std::memcpy(&bits, &v, 4);
      bits = __builtin_bswap32(bits);
      std::memcpy(&v, &bits, 4);
    }
  }
  return image;
}

} // namespace cloudlayer
