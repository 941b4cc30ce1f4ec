#include "rpc3.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

namespace rpc3 {
namespace {

constexpr std::size_t RECORD = 512;  // a header or data record
constexpr std::size_t ENTRY = 128;   // a header entry: 32-byte keyword, 96-byte value
constexpr std::size_t KEY = 32;

struct Reader {
    std::string path;
    std::vector<unsigned char> bytes;
    std::map<std::string, std::string> header;

    [[noreturn]] void fail(const std::string &what) const { throw std::runtime_error(path + ": " + what); }

    // Text of [at, at + n), without the NUL or space padding.
    std::string text(std::size_t at, std::size_t n) const {
        std::string s(reinterpret_cast<const char *>(bytes.data()) + at, n);
        std::size_t end = s.find('\0');
        if (end != std::string::npos) s.resize(end);
        std::size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
        return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    }

    const std::string *get(const std::string &key) const {
        auto it = header.find(key);
        return it == header.end() ? nullptr : &it->second;
    }
    const std::string &require(const std::string &key) const {
        const std::string *v = get(key);
        if (!v) fail("the header has no " + key);
        return *v;
    }
    std::uint64_t integer(const std::string &key, const std::string &value, std::uint64_t min) const {
        char *end = nullptr;
        errno = 0;
        unsigned long long x = std::strtoull(value.c_str(), &end, 10);
        if (value.empty() || value[0] == '-' || *end != '\0' || errno == ERANGE || x < min || x > (1ull << 40))
            fail(key + " = '" + value + "' is not an integer in [" + std::to_string(min) + ", 2^40]");
        return x;
    }
    std::uint64_t integer(const std::string &key, std::uint64_t min) const {
        return integer(key, require(key), min);
    }
    double real(const std::string &key) const {
        const std::string &value = require(key);
        char *end = nullptr;
        double x = std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0' || !std::isfinite(x)) fail(key + " = '" + value + "' is not a finite number");
        return x;
    }
};

}  // namespace

const Channel *File::find(const std::string &name) const {
    for (const Channel &c : channels)
        if (c.name == name) return &c;
    return nullptr;
}

File read(const std::string &path) {
    Reader r{path, {}, {}};
    std::ifstream in(path, std::ios::binary);
    if (!in) r.fail("cannot open (" + std::string(std::strerror(errno)) + ")");
    r.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) r.fail("read error");
    if (r.bytes.size() < RECORD)
        r.fail("truncated: " + std::to_string(r.bytes.size()) + " bytes, less than one 512-byte header record");

    static const char *first[3] = {"FORMAT", "NUM_HEADER_BLOCKS", "NUM_PARAMS"};
    for (int i = 0; i < 3; i++) {
        std::string key = r.text(i * ENTRY, KEY);
        if (key != first[i])
            r.fail("header entry " + std::to_string(i + 1) + " is '" + key + "', expected " + first[i] +
                   " (not an RPC III file?)");
    }
    std::uint64_t blocks = r.integer("NUM_HEADER_BLOCKS", r.text(ENTRY + KEY, ENTRY - KEY), 1);
    std::uint64_t params = r.integer("NUM_PARAMS", r.text(2 * ENTRY + KEY, ENTRY - KEY), 3);
    std::uint64_t data_start = blocks * RECORD;
    if (r.bytes.size() < data_start)
        r.fail("truncated: NUM_HEADER_BLOCKS = " + std::to_string(blocks) + " needs " + std::to_string(data_start) +
               " header bytes, the file has " + std::to_string(r.bytes.size()));
    if (params > blocks * (RECORD / ENTRY))
        r.fail("NUM_PARAMS = " + std::to_string(params) + " entries do not fit into " + std::to_string(blocks) +
               " header records");
    for (std::uint64_t i = 0; i < params; i++) {
        std::string key = r.text(i * ENTRY, KEY);
        if (key.empty()) r.fail("header entry " + std::to_string(i + 1) + " of NUM_PARAMS has an empty keyword");
        if (!r.header.emplace(key, r.text(i * ENTRY + KEY, ENTRY - KEY)).second)
            r.fail("keyword " + key + " appears twice");
    }

    const std::string &format = r.require("FORMAT");
    bool big_endian;
    if (format == "BINARY" || format == "BINARY_IEEE_LITTLE_END") big_endian = false;
    else if (format == "BINARY_IEEE_BIG_END") big_endian = true;
    else r.fail("FORMAT = '" + format + "' (expected BINARY, BINARY_IEEE_LITTLE_END or BINARY_IEEE_BIG_END)");
    if (r.require("FILE_TYPE") != "TIME_HISTORY") r.fail("FILE_TYPE = '" + r.require("FILE_TYPE") + "', expected TIME_HISTORY");

    File f;
    f.delta_t = r.real("DELTA_T");
    if (!(f.delta_t > 0.0)) r.fail("DELTA_T = " + r.require("DELTA_T") + " is not > 0");
    const std::string *dt = r.get("DATA_TYPE");
    f.data_type = dt ? *dt : "SHORT_INTEGER";
    std::size_t size;
    if (f.data_type == "SHORT_INTEGER") size = 2;
    else if (f.data_type == "FLOATING_POINT") size = 4;
    else r.fail("DATA_TYPE = '" + f.data_type + "' (expected SHORT_INTEGER or FLOATING_POINT)");

    std::uint64_t channels = r.integer("CHANNELS", 1);
    std::uint64_t per_frame = r.integer("PTS_PER_FRAME", 1);
    std::uint64_t per_group = r.integer("PTS_PER_GROUP", 1);
    std::uint64_t frames = r.integer("FRAMES", 0);
    if (per_group % per_frame != 0)
        r.fail("PTS_PER_GROUP = " + std::to_string(per_group) + " is not a multiple of PTS_PER_FRAME = " +
               std::to_string(per_frame));
    std::uint64_t frame_points = frames * per_frame;
    std::uint64_t samples = frame_points;
    if (const std::string *s = r.get("SAMPLES")) {
        samples = r.integer("SAMPLES", *s, 0);
        if (samples > frame_points)
            r.fail("SAMPLES = " + std::to_string(samples) + " exceeds FRAMES x PTS_PER_FRAME = " + std::to_string(frame_points));
    }
    std::uint64_t groups = (frames + per_group / per_frame - 1) / (per_group / per_frame);
    // In double first: the product of four header values may overflow 64 bits.
    double need_d = (double)groups * (double)channels * (double)per_group * (double)size;
    std::uint64_t have = r.bytes.size() - data_start;
    if (need_d > (double)have)
        r.fail("truncated: FRAMES = " + std::to_string(frames) + " of " + std::to_string(per_frame) + " points x CHANNELS = " +
               std::to_string(channels) + " need " +
               (need_d < 1.8e19 ? std::to_string((std::uint64_t)need_d) : std::string("over 2^64")) +
               " data bytes, the file has " +
               std::to_string(have));
    std::uint64_t need = groups * channels * per_group * size;  // <= have: no overflow
    if (need > have) r.fail("truncated data");
    if (have - need >= RECORD)
        r.fail(std::to_string(have - need) + " bytes after the data: the header disagrees with the file");

    f.channels.resize(channels);
    std::vector<double> scale(channels, 1.0);
    for (std::uint64_t c = 0; c < channels; c++) {
        std::string n = std::to_string(c + 1);
        const std::string *desc = r.get("DESC.CHAN_" + n), *units = r.get("UNITS.CHAN_" + n);
        f.channels[c].name = desc ? *desc : std::string();
        f.channels[c].units = units ? *units : std::string();
        if (size == 2) scale[c] = r.real("SCALE.CHAN_" + n);
        f.channels[c].values.reserve(samples);
    }

    const unsigned char *p = r.bytes.data() + data_start;
    for (std::uint64_t g = 0, j = 0; g < groups && j < samples; g++, j += per_group) {
        for (std::uint64_t c = 0; c < channels; c++) {
            for (std::uint64_t k = 0; k < per_group; k++, p += size) {
                if (j + k >= samples) continue;
                unsigned char b[4];
                for (std::size_t i = 0; i < size; i++) b[i] = big_endian ? p[size - 1 - i] : p[i];
                double x;
                if (size == 2) {
                    std::int16_t v;
                    std::memcpy(&v, b, 2);
                    x = v * scale[c];
                } else {
                    float v;
                    std::memcpy(&v, b, 4);
                    x = v;
                }
                if (!std::isfinite(x))
                    r.fail("channel " + std::to_string(c + 1) + " (" + f.channels[c].name + "), point " +
                           std::to_string(j + k) + ": value is not finite (data record " +
                           std::to_string((p - r.bytes.data()) / RECORD + 1) + ")");
                f.channels[c].values.push_back(x);
            }
        }
    }
    return f;
}

}  // namespace rpc3
