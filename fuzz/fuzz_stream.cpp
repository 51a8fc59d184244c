// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Streamed reads (bde/io/cloud_stream.h) on any bytes, in any format the content names: in
// chunks of 3 points, one after another, they are the whole read's cloud bit for bit, and
// a file the whole read refuses is refused with the same message. Restarts (a late large
// coordinate, late 16-bit LAS colours, a late BDE header line) are what this searches.
#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <string>

#include "bde/io/cloud_io.h"
#include "bde/io/cloud_stream.h"

#include "fuzz_target.h"

namespace {

struct Concatenate : bde::io::ChunkConsumer {
    bde::PointCloud cloud;
    bool any = false;
    void begin(const bde::io::StreamInfo&) override {
        cloud = bde::PointCloud{};
        any = false;
    }
    void chunk(const bde::PointCloud& c) override {
        if (any) {
            bde::appendPoints(cloud, c);
        } else {
            cloud = c;
            any = true;
        }
    }
};

template <typename T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool samePoints(const bde::PointCloud& a, const bde::PointCloud& b) {
    bool same = sameBits(a.positions, b.positions) && sameBits(a.normals, b.normals) &&
                sameBits(a.colors, b.colors) && sameBits(a.radii, b.radii) &&
                sameBits(a.curvature, b.curvature) && sameBits(a.intensity, b.intensity) &&
                sameBits(a.objectIndex, b.objectIndex) && a.origin == b.origin &&
                a.extras.size() == b.extras.size();
    for (std::size_t e = 0; same && e < a.extras.size(); ++e)
        same = a.extras[e].name == b.extras[e].name &&
               sameBits(a.extras[e].values, b.extras[e].values) &&
               sameBits(a.extras[e].doubles, b.extras[e].doubles);
    return same;
}

[[noreturn]] void finding(const std::string& what) {
    std::fprintf(stderr, "streamed read differs from the whole read: %s\n", what.c_str());
    std::abort();
}

void compareStreamWithWhole(std::string_view bytes) {
    // A file by path, as the tools read one: a memory file under /proc/self/fd.
    const int fd = ::memfd_create("fuzz", MFD_CLOEXEC);
    if (fd < 0 || ::write(fd, bytes.data(), bytes.size()) != ssize_t(bytes.size())) std::abort();
    const std::string path = "/proc/self/fd/" + std::to_string(fd);
    std::string wholeError, streamError;
    bde::PointCloud whole;
    try {
        whole = bde::io::readCloud(path);
    } catch (const bde::InputError& e) {
        wholeError = e.what();
    }
    Concatenate streamed;
    try {
        bde::io::streamCloud(path, {}, streamed, 3);
    } catch (const bde::InputError& e) {
        streamError = e.what();
    }
    ::close(fd);
    if (streamError != wholeError) finding("'" + wholeError + "' against '" + streamError + "'");
    if (wholeError.empty() && !samePoints(whole, streamed.cloud)) finding("the points");
}

}  // namespace

BDE_FUZZ_TARGET(compareStreamWithWhole(bytes))
