// The only C++ in peel: OpenImageIO behind one C function, built as the
// plugin build/peel_oiio.so. peel reads and writes PNG itself (image.c) and
// loads this plugin only for a texture in another format: a program linked
// with OpenImageIO loads its hundreds of libraries, and their time and
// memory, before main runs (docs/performance.md).
#include "io/image.h"

#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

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

static int load(const char *path, double max_mb, PeelImage *img, char *msg, int msg_size)
{
    auto in = ImageInput::open(path);
    if (!in) {
        set_msg(msg, msg_size, "cannot read image: " + first_line(OIIO::geterror()));
        return -1;
    }
    const ImageSpec &spec = in->spec();
    long long w = spec.width, h = spec.height, c = spec.nchannels;
    // the header's size, before anything is decoded
    char big[300];
    if (peel_image_too_large(w, h, c, max_mb, big, (int)sizeof big)) {
        set_msg(msg, msg_size, std::string("cannot read image: ") + big);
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

extern "C" int peel_oiio_load_within(const char *path, double max_mb, PeelImage *img,
                                     char *msg, int msg_size);

extern "C" int peel_oiio_load_within(const char *path, double max_mb, PeelImage *img,
                                     char *msg, int msg_size)
{
    // the format libraries print their own complaints on stderr; the error
    // is reported once, by the caller, so their lines are silenced while
    // reading (images are read before any thread starts)
    fflush(stderr);
    int saved = dup(2), null_fd = open("/dev/null", O_WRONLY);
    if (saved >= 0 && null_fd >= 0)
        dup2(null_fd, 2);
    int rc = load(path, max_mb, img, msg, msg_size);
    if (saved >= 0) {
        dup2(saved, 2);
        close(saved);
    }
    if (null_fd >= 0)
        close(null_fd);
    return rc;
}
