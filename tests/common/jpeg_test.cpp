#include "mapsim/common/jpeg.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "mapsim/common/error.hpp"

namespace mapsim {
namespace {

// A gradient with noise: smooth areas and edges, so that every quality setting changes the bytes.
Image<Rgb8> test_image() {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> noise(-20, 20);
  Image<Rgb8> image(37, 29);  // not a multiple of the 16-pixel 4:2:0 block
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      image(x, y) = {uint8_t(std::clamp(7 * x + noise(rng), 0, 255)), uint8_t(std::clamp(8 * y, 0, 255)),
                     uint8_t(std::clamp(128 + noise(rng), 0, 255))};
  return image;
}

cv::Mat bgr_of(const Image<Rgb8>& image) {
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(image.height(), image.width(), CV_8UC3, const_cast<Rgb8*>(image.data())), bgr,
               cv::COLOR_RGB2BGR);
  return bgr;
}

// The jpeg degradation wrote its datasets through OpenCV's imencode/imdecode: the bytes, and the pixels
// decoded, stay those.
TEST(Jpeg, EncodesAndDecodesAsOpenCvDoes) {
  const Image<Rgb8> image = test_image();
  for (const int quality : {5, 50, 95}) {
    const std::vector<uint8_t> ours = encode_jpeg(image, quality);
    std::vector<uint8_t> theirs;
    ASSERT_TRUE(cv::imencode(".jpg", bgr_of(image), theirs, {cv::IMWRITE_JPEG_QUALITY, quality}));
    EXPECT_EQ(ours, theirs) << "quality " << quality;
    const Image<Rgb8> decoded = decode_jpeg(ours, "test");
    EXPECT_EQ(cv::norm(bgr_of(decoded), cv::imdecode(theirs, cv::IMREAD_COLOR), cv::NORM_INF), 0.0)
        << "quality " << quality;
  }
}

TEST(Jpeg, BytesThatAreNoJpegAreAnErrorNamingWhat) {
  const std::vector<uint8_t> bytes = {0xFF, 0xD8, 0xFF, 0x00, 0x01, 0x02};
  try {
    decode_jpeg(bytes, "texture.jpg");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("texture.jpg: not a readable JPEG image"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mapsim
