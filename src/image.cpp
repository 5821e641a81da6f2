// The only C++ in peel: OpenImageIO wrapped for the C side (image.h).
#include "peel/image.h"

#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include "alloc.h"

using namespace OIIO;

static void set_msg(char *msg, int size, const std::string &s)
{
    if (msg && size > 0)
        snprintf(msg, (size_t)size, "%s", s.c_str());
}

static std::string first_line(std::string s)
{
    size_t nl = s.find('\n');
    if (nl != std::string::npos)
        s.resize(nl);
    return s.empty() ? std::string("unknown image error") : s;
}

static int load(const char *path, PeelImage *img, char *msg, int msg_size);

extern "C" int peel_image_load(const char *path, PeelImage *img, char *msg,
                               int msg_size)
{
    img->width = img->height = img->channels = 0;
    img->pixels = nullptr;
    // libpng and others print their own complaints on stderr; the error is
    // reported once, by the caller, so their lines are silenced while
    // reading (images are read before any thread starts)
    fflush(stderr);
    int saved = dup(2), null_fd = open("/dev/null", O_WRONLY);
    if (saved >= 0 && null_fd >= 0)
        dup2(null_fd, 2);
    int rc = load(path, img, msg, msg_size);
    if (saved >= 0) {
        dup2(saved, 2);
        close(saved);
    }
    if (null_fd >= 0)
        close(null_fd);
    return rc;
}

static int load(const char *path, PeelImage *img, char *msg, int msg_size)
{
    auto in = ImageInput::open(path);
    if (!in) {
        set_msg(msg, msg_size, "cannot read image: " + first_line(OIIO::geterror()));
        return -1;
    }
    const ImageSpec &spec = in->spec();
    long long w = spec.width, h = spec.height, c = spec.nchannels;
    if (w <= 0 || h <= 0 || c <= 0 || w > 65536 || h > 65536 || c > 64) {
        set_msg(msg, msg_size, "image has unusable size");
        return -1;
    }
    float *px = (float *)malloc((size_t)(w * h * c) * sizeof(float));
    if (!px) {
        set_msg(msg, msg_size, "out of memory reading image");
        return -1;
    }
    if (!in->read_image(0, 0, 0, (int)c, TypeDesc::FLOAT, px)) {
        free(px);
        set_msg(msg, msg_size, "cannot decode image: " + first_line(in->geterror()));
        return -1;
    }
    in->close();
    for (long long i = 0; i < w * h * c; i++) {
        if (!(px[i] == px[i]))
            px[i] = 0; // NaN pixels of float images read as 0
    }
    img->width = (int)w;
    img->height = (int)h;
    img->channels = (int)c;
    img->pixels = px;
    return 0;
}

extern "C" void peel_image_free(PeelImage *img)
{
    free(img->pixels);
    img->pixels = nullptr;
}

static int write_image(const char *path, int w, int h, int c, TypeDesc type,
                       const void *px, char *msg, int msg_size)
{
    auto out = ImageOutput::create(path);
    if (!out) {
        set_msg(msg, msg_size, std::string(path) + ": cannot write image: " +
                                   first_line(OIIO::geterror()));
        return -1;
    }
    ImageSpec spec(w, h, c, type);
    // No software/date attributes: the same data gives the same bytes.
    if (!out->open(path, spec) || !out->write_image(type, px) || !out->close()) {
        set_msg(msg, msg_size, std::string(path) + ": cannot write image: " +
                                   first_line(out->geterror()));
        return -1;
    }
    return 0;
}

extern "C" int peel_image_write_gray16(const char *path, int width, int height,
                                       const uint16_t *pixels, char *msg,
                                       int msg_size)
{
    return write_image(path, width, height, 1, TypeDesc::UINT16, pixels, msg,
                       msg_size);
}

extern "C" int peel_image_write_rgb8(const char *path, int width, int height,
                                     const uint8_t *pixels, char *msg,
                                     int msg_size)
{
    return write_image(path, width, height, 3, TypeDesc::UINT8, pixels, msg,
                       msg_size);
}
