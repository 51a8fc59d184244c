// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Colour channels wider than BDE's 8 bits, by the one rule every reader uses: LAS's 16-bit
// RGB, PLY's ushort/uint/short/int red green blue, PCD's U 2 .. I 4 ones. Private to
// modules/io.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bde::io::detail {

/// Wide colour values to 8 bits: the high 8 bits of the channel type's range (v >> (bits -
/// 8), bits 16 for LAS and ushort, 15 for short, 32 for uint, 31 for int), or the values as
/// they are when none in the file exceeds 255 (writers that store 8-bit colours in a wider
/// type), with a note wherever information is lost or a guess was made. A chunk at a time:
/// a chunk with the first value above 255 after colours were handed out as 8-bit makes
/// take() return false, and the read starts over with `wide` (StreamDecisions::wideColour).
class ColourDepth {
  public:
    /// `wide`: an earlier attempt saw a value above 255. `subject` names the channels in the
    /// notes ("RGB"); `asked`, when not empty, what the format asks for ("LAS asks for 16-bit").
    ColourDepth(bool wide, std::string subject, std::string asked = "")
        : wide_(wide), subject_(std::move(subject)), asked_(std::move(asked)) {}

    /// Sets the 3n bytes at `colours` from the 3n non-negative `values` (red green blue per
    /// point) of channels of `bits` bits each (8 for a byte channel). Returns false when
    /// the read must start over as wide.
    bool take(const std::vector<std::uint32_t>& values, const std::array<int, 3>& bits,
              std::uint8_t* colours);
    /// Whether the values are scaled from their types' range (some value exceeds 255).
    bool wide() const { return wide_; }
    /// After the last chunk: what was guessed or lost.
    void addNotes(std::vector<std::string>& notes) const;

  private:
    bool wide_;
    std::string subject_, asked_;
    bool handedOut_ = false, exact_ = true, nonZero_ = false;
    int widest_ = 8;  // bits of the widest channel seen, for the note
};

}  // namespace bde::io::detail
