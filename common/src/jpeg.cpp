#include "mapsim/common/jpeg.hpp"

#include <turbojpeg.h>

#include <memory>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"

namespace mapsim {

namespace {

using Handle = std::unique_ptr<void, int (*)(tjhandle)>;

}  // namespace

std::vector<uint8_t> encode_jpeg(const Image<Rgb8>& image, int quality) {
  MAPSIM_CHECK(quality >= 1 && quality <= 100);
  const Handle handle(tjInitCompress(), tjDestroy);
  MAPSIM_CHECK(handle != nullptr);
  unsigned char* jpeg = nullptr;
  unsigned long size = 0;
  const int status =
      tjCompress2(handle.get(), reinterpret_cast<const unsigned char*>(image.data()), image.width(), 0,
                  image.height(), TJPF_RGB, &jpeg, &size, TJSAMP_420, quality, TJFLAG_ACCURATEDCT);
  const std::unique_ptr<unsigned char, void (*)(unsigned char*)> owned(jpeg, tjFree);
  if (status != 0)
    throw_error("jpeg: encoding a {}x{} image failed: {}", image.width(), image.height(),
                tjGetErrorStr2(handle.get()));
  return {jpeg, jpeg + size};
}

Image<Rgb8> decode_jpeg(std::span<const uint8_t> bytes, const std::string& what) {
  const Handle handle(tjInitDecompress(), tjDestroy);
  MAPSIM_CHECK(handle != nullptr);
  int width = 0, height = 0, subsampling = 0, colorspace = 0;
  // A header TurboJPEG cannot parse can still leave it answering 0 with no size.
  if (tjDecompressHeader3(handle.get(), bytes.data(), bytes.size(), &width, &height, &subsampling,
                          &colorspace) != 0 ||
      width <= 0 || height <= 0)
    throw_error("{}: not a readable JPEG image ({})", what, tjGetErrorStr2(handle.get()));
  check_image_sides(width, height, "JPEG", what);
  Image<Rgb8> image(width, height);
  if (tjDecompress2(handle.get(), bytes.data(), bytes.size(), reinterpret_cast<unsigned char*>(image.data()),
                    width, 0, height, TJPF_RGB, TJFLAG_ACCURATEDCT) != 0)
    throw_error("{}: not a readable JPEG image ({})", what, tjGetErrorStr2(handle.get()));
  return image;
}

}  // namespace mapsim
