// A small reader of RPC III time-history files (the drive files `kingpin realize -o drive.rsp`
// writes; layout in docs/rpc3.md). SHORT_INTEGER (value = count x SCALE.CHAN_n) and
// FLOATING_POINT (IEEE f32), little- or big-endian, any frame and group size, SAMPLES honoured.
// Every error is a std::runtime_error whose message starts with the file name and names the
// keyword or record at fault.
#pragma once

#include <string>
#include <vector>

namespace rpc3 {

struct Channel {
    std::string name;   // DESC.CHAN_n
    std::string units;  // UNITS.CHAN_n
    std::vector<double> values;
};

struct File {
    double delta_t = 0.0;        // DELTA_T [s]
    std::string data_type;       // SHORT_INTEGER or FLOATING_POINT
    std::vector<Channel> channels;

    // The channel named `name`, or nullptr.
    const Channel *find(const std::string &name) const;
    std::size_t points() const { return channels.empty() ? 0 : channels[0].values.size(); }
};

File read(const std::string &path);

}  // namespace rpc3
