// libjpeg's error handling is a longjmp out of the library; every decode step that may fail runs
// inside run_guarded, whose frame holds no C++ object that needs destroying.
#include "drivers/camera/mjpeg/mjpeg_decoder.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include <jpeglib.h>

namespace handgrid::drivers {

namespace {

// base comes first, so libjpeg's jpeg_error_mgr* is also a pointer to the whole manager.
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
  std::uint64_t warnings;
};

}  // namespace

struct MjpegDecoder::State {
  jpeg_decompress_struct cinfo{};
  ErrorManager error{};
};

namespace {

void error_exit(j_common_ptr cinfo) {
  auto* manager = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, manager->message);
  std::longjmp(manager->jump, 1);
}

void count_warning(j_common_ptr cinfo, int level) {
  if (level < 0) {
    reinterpret_cast<ErrorManager*>(cinfo->err)->warnings++;
  }
}

// Full-range JFIF levels to the limited range of OpenCV's I420 (BT.601: Y 16-235, C 16-240).
struct LimitedRange {
  unsigned char luma[256];
  unsigned char chroma[256];
  LimitedRange() {
    for (int v = 0; v < 256; ++v) {
      luma[v] = static_cast<unsigned char>(16 + (v * 219 + 127) / 255);
      const int c = (v - 128) * 224;
      chroma[v] = static_cast<unsigned char>(128 + (c >= 0 ? (c + 127) / 255 : (c - 127) / 255));
    }
  }
};

void ycbcr_to_i420(const cv::Mat& ycbcr, cv::Mat& out) {
  static const LimitedRange range;
  const int w = ycbcr.cols & ~1, h = ycbcr.rows & ~1;
  out.create(h * 3 / 2, w, CV_8UC1);
  unsigned char* y_plane = out.data;
  unsigned char* u_plane = y_plane + static_cast<std::size_t>(w) * h;
  unsigned char* v_plane = u_plane + static_cast<std::size_t>(w / 2) * (h / 2);
  for (int r = 0; r < h; r += 2) {
    const unsigned char* top = ycbcr.ptr<unsigned char>(r);
    const unsigned char* bottom = ycbcr.ptr<unsigned char>(r + 1);
    unsigned char* y_top = y_plane + static_cast<std::size_t>(r) * w;
    unsigned char* y_bottom = y_top + w;
    unsigned char* u = u_plane + static_cast<std::size_t>(r / 2) * (w / 2);
    unsigned char* v = v_plane + static_cast<std::size_t>(r / 2) * (w / 2);
    for (int c = 0; c < w; c += 2) {
      const unsigned char* a = top + 3 * c;
      const unsigned char* b = bottom + 3 * c;
      y_top[c] = range.luma[a[0]];
      y_top[c + 1] = range.luma[a[3]];
      y_bottom[c] = range.luma[b[0]];
      y_bottom[c + 1] = range.luma[b[3]];
      u[c / 2] = range.chroma[(a[1] + a[4] + b[1] + b[4] + 2) / 4];
      v[c / 2] = range.chroma[(a[2] + a[5] + b[2] + b[5] + 2) / 4];
    }
  }
}

// One whole decode into `target` (sized here from the header). Returns false after libjpeg gave
// up; its message is in s.error.message.
bool run_guarded(MjpegDecoder::State& s, const unsigned char* data, std::size_t size,
                 J_COLOR_SPACE space, int scale_denom, cv::Mat& target) {
  if (setjmp(s.error.jump)) {
    jpeg_abort_decompress(&s.cinfo);
    return false;
  }
  jpeg_mem_src(&s.cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&s.cinfo, TRUE);
  s.cinfo.out_color_space = space;
  s.cinfo.scale_num = 1;
  s.cinfo.scale_denom = static_cast<unsigned>(scale_denom);
  jpeg_start_decompress(&s.cinfo);
  target.create(static_cast<int>(s.cinfo.output_height), static_cast<int>(s.cinfo.output_width),
                CV_8UC3);
  while (s.cinfo.output_scanline < s.cinfo.output_height) {
    JSAMPROW row = target.ptr<unsigned char>(static_cast<int>(s.cinfo.output_scanline));
    jpeg_read_scanlines(&s.cinfo, &row, 1);
  }
  jpeg_finish_decompress(&s.cinfo);
  return true;
}

}  // namespace

cv::Size mjpeg_scaled_size(cv::Size full_px, int scale_denom) {
  return {(full_px.width + scale_denom - 1) / scale_denom,
          (full_px.height + scale_denom - 1) / scale_denom};
}

MjpegDecoder::MjpegDecoder() : state_(std::make_unique<State>()) {
  state_->cinfo.err = jpeg_std_error(&state_->error.base);
  state_->error.base.error_exit = error_exit;
  state_->error.base.emit_message = count_warning;
  jpeg_create_decompress(&state_->cinfo);
}

MjpegDecoder::~MjpegDecoder() { jpeg_destroy_decompress(&state_->cinfo); }

std::uint64_t MjpegDecoder::warnings() const { return state_->error.warnings; }

void MjpegDecoder::decode(const unsigned char* data, std::size_t size, PixelFormat format,
                          int scale_denom, cv::Mat& out) {
  if (scale_denom != 1 && scale_denom != 2 && scale_denom != 4 && scale_denom != 8) {
    throw std::invalid_argument("MJPEG scale must be 1/1, 1/2, 1/4 or 1/8");
  }
  if (format != PixelFormat::bgr24 && format != PixelFormat::yuv420) {
    throw std::invalid_argument("MJPEG decodes to BGR24 or I420 only");
  }
  const J_COLOR_SPACE space = format == PixelFormat::bgr24 ? JCS_EXT_BGR : JCS_YCbCr;
  cv::Mat& target = format == PixelFormat::bgr24 ? out : ycbcr_;
  if (!run_guarded(*state_, data, size, space, scale_denom, target)) {
    throw MjpegError(std::string("MJPEG frame: ") + state_->error.message);
  }
  if (format == PixelFormat::yuv420) ycbcr_to_i420(ycbcr_, out);
}

}  // namespace handgrid::drivers
