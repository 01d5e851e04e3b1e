#include "core/image_file.hpp"

#include <dlfcn.h>
#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>
// After jpeglib.h: the message codes (JWRN_HIT_MARKER).
#include <jerror.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <vector>

namespace minav::io {
namespace {

// cv::imread's flags (opencv2/imgcodecs.hpp), for the imgcodecs fallback.
constexpr int kReadUnchanged = -1;
constexpr int kReadGray = 0;
constexpr int kReadColor = 1;

int imgcodecs_flag(ImageMode mode) {
  switch (mode) {
    case ImageMode::kGray:
      return kReadGray;
    case ImageMode::kColor:
      return kReadColor;
    case ImageMode::kUnchanged:
      break;
  }
  return kReadUnchanged;
}

// ---- PNG ----------------------------------------------------------------------------------------

bool is_png(std::span<const std::uint8_t> b) {
  return b.size() >= 8 && png_sig_cmp(b.data(), 0, 8) == 0;
}

struct MemorySource {
  std::span<const std::uint8_t> bytes;
  std::size_t at = 0;
};

void read_from_memory(png_structp png, png_bytep out, png_size_t n) {
  auto* source = static_cast<MemorySource*>(png_get_io_ptr(png));
  if (n > source->bytes.size() - source->at)
    png_error(png, "truncated PNG data");
  std::memcpy(out, source->bytes.data() + source->at, n);
  source->at += n;
}

// libpng's warnings (e.g. a known incorrect sRGB profile) are not errors; its errors end the
// decoding (the caller reports the file).
void ignore_warning(png_structp, png_const_charp) {}
[[noreturn]] void quiet_error(png_structp png, png_const_charp) {
  png_longjmp(png, 1);
}

struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngReader() {
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, quiet_error, ignore_warning);
    if (png != nullptr)
      info = png_create_info_struct(png);
  }
  ~PngReader() { png_destroy_read_struct(&png, &info, nullptr); }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;
};

// The transformations of OpenCV's PNG decoder, so that the pixels are those of cv::imread.
// `out` and `rows` belong to the caller: nothing that this frame owns is modified after setjmp.
bool decode_png(PngReader& r, MemorySource& source, ImageMode mode, cv::Mat& out,
                std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(r.png)))
    return false;
  png_set_read_fn(r.png, &source, read_from_memory);
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
  // Under the fuzzer, damaged checksums do not stop the decoding: the mutated bytes reach the
  // code past them (as libpng's own fuzz target does).
  png_set_crc_action(r.png, PNG_CRC_QUIET_USE, PNG_CRC_QUIET_USE);
  png_set_option(r.png, PNG_IGNORE_ADLER32, PNG_OPTION_ON);
#endif
  png_read_info(r.png, r.info);
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int color_type = 0;
  png_get_IHDR(r.png, r.info, &width, &height, &bit_depth, &color_type, nullptr, nullptr, nullptr);
  // The header states the size before any pixel: a file of a hundred bytes may claim 1000000 x
  // 1000000 pixels, a terabyte whose allocation throws. Refused before anything is allocated.
  if (std::uint64_t{width} * height > kMaxImagePixels)
    return false;
  int channels = 1;
  int depth = CV_8U;
  if (mode == ImageMode::kColor) {
    channels = 3;
  } else if (mode == ImageMode::kUnchanged) {
    if (color_type == PNG_COLOR_TYPE_RGB || color_type == PNG_COLOR_TYPE_PALETTE) {
      png_bytep trans = nullptr;
      int num_trans = 0;
      png_color_16p trans_values = nullptr;
      png_get_tRNS(r.png, r.info, &trans, &num_trans, &trans_values);
      channels = num_trans > 0 ? 4 : 3;
    } else if (color_type == PNG_COLOR_TYPE_GRAY_ALPHA || color_type == PNG_COLOR_TYPE_RGB_ALPHA) {
      channels = 4;
    }
    if (bit_depth == 16)
      depth = CV_16U;
  }
  const bool color = channels > 1;
  if (bit_depth == 16) {
    if (depth == CV_8U)
      png_set_strip_16(r.png);
    else
      png_set_swap(r.png);  // little-endian host
  }
  if (channels < 4)
    png_set_strip_alpha(r.png);
  else
    png_set_tRNS_to_alpha(r.png);
  if (color_type == PNG_COLOR_TYPE_PALETTE)
    png_set_palette_to_rgb(r.png);
  if ((color_type & PNG_COLOR_MASK_COLOR) == 0 && bit_depth < 8)
    png_set_expand_gray_1_2_4_to_8(r.png);
  if ((color_type & PNG_COLOR_MASK_COLOR) != 0 && color)
    png_set_bgr(r.png);
  else if (color)
    png_set_gray_to_rgb(r.png);
  else
    png_set_rgb_to_gray(r.png, 1, 0.299, 0.587);
  (void)png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  if (png_get_channels(r.png, r.info) != channels ||
      png_get_rowbytes(r.png, r.info) !=
          static_cast<png_size_t>(width) * channels * (depth == CV_16U ? 2 : 1)) {
    return false;  // a layout the transformations above do not give (not expected)
  }
  out.create(static_cast<int>(height), static_cast<int>(width), CV_MAKETYPE(depth, channels));
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y)
    rows[y] = out.ptr<png_byte>(static_cast<int>(y));
  png_read_image(r.png, rows.data());
  png_read_end(r.png, nullptr);
  return true;
}

cv::Mat png_decode(std::span<const std::uint8_t> bytes, ImageMode mode) {
  PngReader r;
  if (r.png == nullptr || r.info == nullptr)
    return {};
  MemorySource source{bytes, 0};
  cv::Mat out;
  std::vector<png_bytep> rows;
  if (!decode_png(r, source, mode, out, rows))
    return {};
  return out;
}

struct PngWriter {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngWriter() {
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, quiet_error, ignore_warning);
    if (png != nullptr)
      info = png_create_info_struct(png);
  }
  ~PngWriter() { png_destroy_write_struct(&png, &info); }
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;
};

void write_to_vector(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}

void flush_nothing(png_structp) {}

// OpenCV's PNG encoder settings without parameters: the SUB filter, the fastest deflate level
// and run-length matching (gray camera images: fast, and about 40 % of the raw size).
bool encode_png(PngWriter& w, const cv::Mat& image, std::vector<std::uint8_t>& out,
                std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(w.png)))
    return false;
  png_set_write_fn(w.png, &out, write_to_vector, flush_nothing);
  png_set_filter(w.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(w.png, Z_BEST_SPEED);
  png_set_compression_strategy(w.png, Z_RLE);
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), 8,
               image.channels() == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(w.png, w.info);
  png_set_bgr(w.png);
  rows.resize(static_cast<std::size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y)
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.ptr<png_byte>(y));
  png_write_image(w.png, rows.data());
  png_write_end(w.png, nullptr);
  return true;
}

// ---- JPEG ---------------------------------------------------------------------------------------

bool is_jpeg(std::span<const std::uint8_t> b) {
  return b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF;
}

struct JpegError {
  jpeg_error_mgr manager{};  // first: the callbacks get its address
  std::jmp_buf jump{};
  bool truncated = false;  // the data ended before the image did
};

void jpeg_fail(j_common_ptr cinfo) {
  std::longjmp(reinterpret_cast<JpegError*>(cinfo->err)->jump, 1);
}

// Warnings are not printed. One says the scan data ended before the image did (the decoder met
// the end marker libjpeg puts where the data runs out): libjpeg fills the rest with gray, and
// OpenCV would return that image; a cut file is refused here instead. A file that lacks only its
// end marker (JWRN_JPEG_EOF alone) has every pixel and is read.
void jpeg_quiet(j_common_ptr cinfo, int level) {
  if (level < 0 && cinfo->err->msg_code == JWRN_HIT_MARKER)
    reinterpret_cast<JpegError*>(cinfo->err)->truncated = true;
}

struct JpegReader {
  jpeg_decompress_struct cinfo{};
  JpegError error;
  bool created = false;
  ~JpegReader() {
    if (created)
      jpeg_destroy_decompress(&cinfo);
  }
};

// OpenCV's JPEG decoder: libjpeg's defaults, the colour converted by libjpeg (BGR, or the
// luminance for gray). CMYK images are left to imgcodecs (false, with `cmyk` set).
bool decode_jpeg(JpegReader& r, std::span<const std::uint8_t> bytes, ImageMode mode, cv::Mat& out,
                 bool& cmyk) {
  r.cinfo.err = jpeg_std_error(&r.error.manager);
  r.error.manager.error_exit = jpeg_fail;
  r.error.manager.emit_message = jpeg_quiet;
  if (setjmp(r.error.jump))
    return false;
  jpeg_create_decompress(&r.cinfo);
  r.created = true;
  jpeg_mem_src(&r.cinfo, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&r.cinfo, TRUE);
  // As for PNG: a few hundred bytes may claim 65500 x 65500 pixels (4 GB, which libjpeg would
  // fill with gray where the data lacks), and a progressive one as much again for its scans.
  if (std::uint64_t{r.cinfo.image_width} * r.cinfo.image_height > kMaxImagePixels)
    return false;
  if (r.cinfo.num_components == 4) {
    cmyk = true;
    return false;
  }
  const int channels =
      mode == ImageMode::kColor || (mode == ImageMode::kUnchanged && r.cinfo.num_components > 1)
          ? 3
          : 1;
  r.cinfo.out_color_space = channels == 3 ? JCS_EXT_BGR : JCS_GRAYSCALE;
  r.cinfo.out_color_components = channels;
  jpeg_start_decompress(&r.cinfo);
  // A progressive JPEG's scans are all read here: cut, it has no more to give.
  if (r.cinfo.output_components != channels || r.error.truncated)
    return false;
  out.create(static_cast<int>(r.cinfo.output_height), static_cast<int>(r.cinfo.output_width),
             CV_MAKETYPE(CV_8U, channels));
  while (r.cinfo.output_scanline < r.cinfo.output_height) {
    JSAMPROW row = out.ptr<JSAMPLE>(static_cast<int>(r.cinfo.output_scanline));
    jpeg_read_scanlines(&r.cinfo, &row, 1);
    // The data ended: the rows left would be libjpeg's gray, and the image is refused anyway.
    if (r.error.truncated)
      return false;
  }
  jpeg_finish_decompress(&r.cinfo);
  return !r.error.truncated;
}

// ---- imgcodecs, loaded on first need ------------------------------------------------------------

// cv::imdecode(InputArray, int) and cv::imencode(const String&, InputArray, std::vector<uchar>&,
// const std::vector<int>&), looked up by their (Itanium C++ ABI) names in the library this build
// was configured with.
using ImdecodeFn = cv::Mat (*)(const cv::_InputArray&, int);
using ImencodeFn = bool (*)(const std::string&, const cv::_InputArray&, std::vector<uchar>&,
                            const std::vector<int>&);

struct Imgcodecs {
  ImdecodeFn imdecode = nullptr;
  ImencodeFn imencode = nullptr;
  std::string error;
};

const Imgcodecs& imgcodecs() {
  static const Imgcodecs loaded = [] {
    Imgcodecs c;
    void* library = dlopen(MINAV_IMGCODECS_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      const char* e = dlerror();
      c.error = std::string("cannot load OpenCV's image codecs (") + MINAV_IMGCODECS_SONAME +
                "): " + (e != nullptr ? e : "unknown error");
      return c;
    }
    c.imdecode =
        reinterpret_cast<ImdecodeFn>(dlsym(library, "_ZN2cv8imdecodeERKNS_11_InputArrayEi"));
    c.imencode = reinterpret_cast<ImencodeFn>(
        dlsym(library,
              "_ZN2cv8imencodeERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEERKNS_11_"
              "InputArrayERSt6vectorIhSaIhEERKSB_IiSaIiEE"));
    if (c.imdecode == nullptr || c.imencode == nullptr)
      c.error = std::string("OpenCV's image codecs (") + MINAV_IMGCODECS_SONAME +
                ") lack cv::imdecode or cv::imencode";
    return c;
  }();
  return loaded;
}

cv::Mat fallback_decode(std::span<const std::uint8_t> bytes, ImageMode mode) {
  const Imgcodecs& c = imgcodecs();
  if (c.imdecode == nullptr || bytes.empty())
    return {};
  const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1,
                       const_cast<std::uint8_t*>(bytes.data()));
  try {
    return c.imdecode(buffer, imgcodecs_flag(mode));
  } catch (const cv::Exception&) {
    return {};
  }
}

bool read_bytes(const std::filesystem::path& file, std::vector<std::uint8_t>& bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

std::string lower_extension(const std::filesystem::path& file) {
  std::string e = file.extension().string();
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return e;
}

}  // namespace

cv::Mat decode_image(std::span<const std::uint8_t> bytes, ImageMode mode) {
  // A PNG or JPEG that libpng or libjpeg cannot read, imgcodecs (built on them) cannot either.
  if (is_png(bytes))
    return png_decode(bytes, mode);
  if (is_jpeg(bytes)) {
    JpegReader r;
    cv::Mat out;
    bool cmyk = false;
    if (decode_jpeg(r, bytes, mode, out, cmyk))
      return out;
    if (!cmyk)
      return {};
  }
  return fallback_decode(bytes, mode);
}

cv::Mat read_image(const std::filesystem::path& file, ImageMode mode) {
  std::vector<std::uint8_t> bytes;
  if (!read_bytes(file, bytes))
    return {};
  return decode_image(bytes, mode);
}

bool write_image(const std::filesystem::path& file, const cv::Mat& image, std::string* error) {
  const auto fail = [&](const std::string& why) {
    if (error != nullptr)
      *error = why;
    return false;
  };
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    return fail("expected an 8-bit gray or BGR image");
  std::vector<std::uint8_t> bytes;
  const std::string extension = lower_extension(file);
  std::error_code status_error;
  if (std::filesystem::is_directory(file, status_error))
    return fail("is a folder (expected an image file name)");
  if (extension.empty())
    return fail("no file extension (expected .png, or another image format such as .jpg)");
  if (extension == ".png") {
    PngWriter w;
    std::vector<png_bytep> rows;
    if (w.png == nullptr || w.info == nullptr || !encode_png(w, image, bytes, rows))
      return fail("cannot encode the PNG image");
  } else {
    const Imgcodecs& c = imgcodecs();
    if (c.imencode == nullptr)
      return fail(c.error);
    try {
      if (!c.imencode(extension, image, bytes, {}))
        return fail("cannot encode an image as '" + extension + "'");
    } catch (const cv::Exception& e) {
      if (e.err.find("could not find encoder") == std::string::npos)
        return fail("cannot encode an image as '" + extension + "': " + e.err);
      return fail("no image format has the extension '" + extension +
                  "' (expected .png, or another image format such as .jpg)");
    }
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out)
    return fail("cannot open the file for writing");
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out)
    return fail("cannot write the file");
  return true;
}

}  // namespace minav::io
