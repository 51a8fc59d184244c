// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "colour_depth.h"

#include <algorithm>
#include <cmath>

namespace bde::io::detail {

namespace {

// The 8 bits of value v of a channel of `bits` bits.
std::uint8_t highByte(std::uint32_t v, int bits) {
    return static_cast<std::uint8_t>(bits > 8 ? v >> (bits - 8) : v);
}

// Whether c, widened back as BDE's writers widen (c x 257 for 16 bits: c (2^bits - 1) / 255
// rounded), gives v again: then nothing was lost.
bool widensBackTo(std::uint8_t c, std::uint32_t v, int bits) {
    if (bits <= 8) return c == v;
    const double full = std::ldexp(1.0, bits) - 1;
    return std::nearbyint(c * full / 255) == double(v);
}

}  // namespace

bool ColourDepth::take(const std::vector<std::uint32_t>& values, const std::array<int, 3>& bits,
                       std::uint8_t* colours) {
    if (values.empty()) return true;
    const bool above = std::any_of(values.begin(), values.end(), [](auto v) { return v > 255; });
    if (above && !wide_) {
        wide_ = true;
        if (handedOut_) return false;
    }
    widest_ = std::max({widest_, bits[0], bits[1], bits[2]});
    nonZero_ = nonZero_ || std::any_of(values.begin(), values.end(), [](auto v) { return v; });
    for (std::size_t k = 0; k < values.size(); ++k) {
        const int b = bits[k % 3];
        colours[k] = wide_ ? highByte(values[k], b) : static_cast<std::uint8_t>(values[k]);
        exact_ = exact_ && (!wide_ || widensBackTo(colours[k], values[k], b));
    }
    handedOut_ = true;
    return true;
}

void ColourDepth::addNotes(std::vector<std::string>& notes) const {
    if (!handedOut_) return;
    const std::string asked = asked_.empty() ? "" : " (" + asked_ + ")";
    if (!wide_ && nonZero_)
        notes.push_back(subject_ + ": no value exceeds 255, so the colours were taken as 8-bit" +
                        asked);
    else if (wide_ && !exact_)
        notes.push_back(subject_ + ": " + std::to_string(widest_) +
                        "-bit colours reduced to their high 8 bits (BDE keeps 8-bit sRGB)");
}

}  // namespace bde::io::detail
