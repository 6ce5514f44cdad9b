// jpeg: compression artefacts of a lossy link, by re-encoding with OpenCV (libjpeg, 4:2:0 chroma) at
// quality 100 - round(95 s) (5 at severity 1) and decoding.
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "kernels.hpp"
#include "mapsim/common/error.hpp"

namespace mapsim::degradations {

void jpeg(Image<Rgb8>& image, const Image<float>&, double severity, std::mt19937_64&) {
  const int quality = 100 - static_cast<int>(std::lround(95 * severity));
  const cv::Mat rgb(image.height(), image.width(), CV_8UC3, image.data());
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<uint8_t> bytes;
  MAPSIM_CHECK(cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, quality}));
  const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_COLOR);
  MAPSIM_CHECK(decoded.rows == image.height() && decoded.cols == image.width() && decoded.isContinuous());
  cv::Mat out;
  cv::cvtColor(decoded, out, cv::COLOR_BGR2RGB);
  std::memcpy(image.data(), out.data, image.size() * sizeof(Rgb8));
}

}  // namespace mapsim::degradations
