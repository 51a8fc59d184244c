// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Which PointCloud attribute each column of a PCD, PLY or BDE file fills (by name and
// type), and the cloud's arrays sized and bound for a chunk of rows.
#include <algorithm>
#include <array>
#include <map>
#include <unordered_set>

#include "columns.h"

namespace bde::io::detail {

std::size_t scalarSize(ScalarType type) {
    switch (type) {
        case ScalarType::Int8:
        case ScalarType::UInt8:
            return 1;
        case ScalarType::Int16:
        case ScalarType::UInt16:
            return 2;
        case ScalarType::Int32:
        case ScalarType::UInt32:
        case ScalarType::Float32:
            return 4;
        case ScalarType::Float64:
            return 8;
    }
    return 0;
}

bool isInteger(ScalarType type) {
    return type != ScalarType::Float32 && type != ScalarType::Float64;
}

namespace {

// The attribute a column name stands for, and which component of it.
struct Role {
    enum class What { Position, Normal, Channel, Packed, Radius, Curvature, Intensity, Object };
    static constexpr std::size_t kWhats = std::size_t(What::Object) + 1;
    What what;
    int component;
};

const std::map<std::string, Role, std::less<>>& roles() {
    using W = Role::What;
    static const std::map<std::string, Role, std::less<>> table = {
        {"x", {W::Position, 0}},
        {"y", {W::Position, 1}},
        {"z", {W::Position, 2}},
        {"normal_x", {W::Normal, 0}},
        {"normal_y", {W::Normal, 1}},
        {"normal_z", {W::Normal, 2}},
        {"nx", {W::Normal, 0}},
        {"ny", {W::Normal, 1}},
        {"nz", {W::Normal, 2}},
        {"red", {W::Channel, 0}},
        {"green", {W::Channel, 1}},
        {"blue", {W::Channel, 2}},
        {"r", {W::Channel, 0}},
        {"g", {W::Channel, 1}},
        {"b", {W::Channel, 2}},
        {"diffuse_red", {W::Channel, 0}},
        {"diffuse_green", {W::Channel, 1}},
        {"diffuse_blue", {W::Channel, 2}},
        {"rgb", {W::Packed, 0}},
        {"rgba", {W::Packed, 0}},
        {"radius", {W::Radius, 0}},
        {"curvature", {W::Curvature, 0}},
        {"intensity", {W::Intensity, 0}},
        {"object", {W::Object, 0}},
    };
    return table;
}

// The role a column plays; none (an extra field) for a colour channel or object index of a
// non-integer type (PLY "red" as float, say) and a packed colour of another width.
const Role* roleOf(const Column& c) {
    using W = Role::What;
    auto it = roles().find(c.name);
    if (it == roles().end()) return nullptr;
    const Role& r = it->second;
    if ((r.what == W::Channel || r.what == W::Object) && !isInteger(c.type)) return nullptr;
    if (r.what == W::Packed && c.type != ScalarType::Float32 && c.type != ScalarType::UInt32 &&
        c.type != ScalarType::Int32)
        return nullptr;
    return &r;
}

// How many columns name each component of each attribute.
class RoleCounts {
  public:
    using W = Role::What;
    int count(W what, int component) const { return seen_[std::size_t(what)][component]; }
    int components(W what) const { return count(what, 0) + count(what, 1) + count(what, 2); }
    bool has(W what) const { return components(what) > 0; }
    void add(const Role& r) { ++seen_[std::size_t(r.what)][r.component]; }

  private:
    std::array<std::array<int, 3>, Role::kWhats> seen_{};
};

// Counts the roles the columns name; refuses a repeated one (a packed colour and colour
// channels repeat each other) and incomplete positions, normals or channels.
RoleCounts countRoles(const std::vector<Column>& columns, const ErrorLocation& where) {
    using W = Role::What;
    RoleCounts counts;
    for (const Column& c : columns) {
        const Role* r = roleOf(c);
        if (!r) continue;
        if (counts.count(r->what, r->component) > 0 ||
            (r->what == W::Packed && counts.has(W::Channel)) ||
            (r->what == W::Channel && counts.has(W::Packed)))
            throw InputError(where, "field '" + c.name + "' repeats an attribute given before");
        counts.add(*r);
    }
    if (counts.components(W::Position) != 3) throw InputError(where, "expected fields x, y and z");
    if (counts.has(W::Normal) && counts.components(W::Normal) != 3)
        throw InputError(where, "expected all three normal components");
    if (counts.has(W::Channel) && counts.components(W::Channel) != 3)
        throw InputError(where, "expected all three colour channels red, green, blue");
    return counts;
}

// The bits of a colour channel of `type`: its non-negative range.
int bitsOf(ScalarType type) {
    switch (type) {
        case ScalarType::UInt16:
            return 16;
        case ScalarType::Int16:
            return 15;
        case ScalarType::UInt32:
            return 32;
        case ScalarType::Int32:
            return 31;
        default:
            return 8;
    }
}

// Sizes the cloud's arrays for n points of the attributes present (positions always);
// double coordinates (any x, y or z column of type double) go to `wide`. Returns whether
// they do.
bool allocateArrays(const std::vector<Column>& columns, const RoleCounts& counts, std::size_t n,
                    PointCloud& cloud, std::vector<double>* wide) {
    using W = Role::What;
    cloud.positions.assign(3 * n, 0.0f);
    bool widePositions = false;
    if (wide) {
        for (const Column& c : columns) {
            const Role* r = roleOf(c);
            widePositions |= r && r->what == W::Position && c.type == ScalarType::Float64;
        }
        if (widePositions) wide->assign(3 * n, 0.0);
    }
    if (counts.has(W::Normal)) cloud.normals.assign(3 * n, 0.0f);
    if (counts.has(W::Channel) || counts.has(W::Packed)) cloud.colors.assign(3 * n, 0);
    if (counts.has(W::Radius)) cloud.radii.assign(n, 0.0f);
    if (counts.has(W::Curvature)) cloud.curvature.assign(n, 0.0f);
    if (counts.has(W::Intensity)) cloud.intensity.assign(n, 0.0f);
    if (counts.has(W::Object)) cloud.objectIndex.assign(n, 0);
    std::size_t extraCount = 0;
    for (const Column& c : columns) extraCount += roleOf(c) == nullptr && c.name != "_";
    cloud.extras.reserve(extraCount);  // pointers into extras stay valid while binding
    return widePositions;
}

// Where the values of a column with role r go: colour channels to `colourValues` when it
// is not null (some channel is wider than a byte), else to the cloud's bytes.
void bindRole(const Role& r, PointCloud& cloud, double* wide, std::uint32_t* colourValues,
              Binding& b) {
    using W = Role::What;
    using K = Binding::Kind;
    // Component k of an interleaved array; an empty array's data() may be null, and null
    // plus an offset is undefined even when nothing is ever read through it.
    auto component = [&r](auto* base) { return base ? base + r.component : base; };
    const bool perComponent = r.what == W::Position || r.what == W::Normal || r.what == W::Channel;
    b.stride = perComponent || r.what == W::Packed ? 3 : 1;
    switch (r.what) {
        case W::Position:
            if (wide) {
                b.kind = K::Double;
                b.doubles = component(wide);
            } else {
                b.kind = K::Float;
                b.floats = component(cloud.positions.data());
            }
            break;
        case W::Normal:
            b.kind = K::Float;
            b.floats = component(cloud.normals.data());
            break;
        case W::Channel:
            if (colourValues) {
                b.kind = K::WideChannel;
                b.uints = component(colourValues);
            } else {
                b.kind = K::Byte;
                b.bytes = component(cloud.colors.data());
            }
            break;
        case W::Packed:
            b.kind = K::PackedRgb;
            b.bytes = cloud.colors.data();
            break;
        case W::Radius:
            b.kind = K::Float;
            b.floats = cloud.radii.data();
            break;
        case W::Curvature:
            b.kind = K::Float;
            b.floats = cloud.curvature.data();
            break;
        case W::Intensity:
            b.kind = K::Float;
            b.floats = cloud.intensity.data();
            break;
        case W::Object:
            b.kind = K::UInt;
            b.uints = cloud.objectIndex.data();
            break;
    }
}

}  // namespace

bool readsAsAttribute(const Column& c) { return roleOf(c) != nullptr; }

bool namesAttribute(const std::string& name) { return roles().count(name) > 0; }

std::array<int, 3> channelBits(const std::vector<Column>& columns) {
    std::array<int, 3> bits = {8, 8, 8};
    for (const Column& c : columns)
        if (const Role* r = roleOf(c); r && r->what == Role::What::Channel)
            bits[std::size_t(r->component)] = bitsOf(c.type);
    return bits;
}

std::vector<Binding> bindColumns(const std::vector<Column>& columns, std::size_t n,
                                 PointCloud& cloud, const ErrorLocation& where,
                                 std::vector<double>* wide,
                                 std::vector<std::uint32_t>* colourValues) {
    if (columns.size() > kMaxColumns)
        throw InputError(where, std::to_string(columns.size()) + " fields; BDE reads at most " +
                                    std::to_string(kMaxColumns));
    const RoleCounts counts = countRoles(columns, where);
    const bool widePositions = allocateArrays(columns, counts, n, cloud, wide);
    const std::array<int, 3> bits = channelBits(columns);
    const bool wideColours = colourValues && counts.has(Role::What::Channel) &&
                             std::max({bits[0], bits[1], bits[2]}) > 8;
    if (wideColours) colourValues->assign(3 * n, 0);
    std::vector<Binding> bindings;
    bindings.reserve(columns.size());
    std::unordered_set<std::string> extraNames;  // a linear check: headers may be huge
    for (const Column& c : columns) {
        Binding b;
        b.type = c.type;
        b.offset = c.offset;
        b.name = &c.name;
        if (c.name == "_") {  // PCL's alignment padding: no data
            b.kind = Binding::Kind::Skip;
        } else if (const Role* r = roleOf(c)) {
            bindRole(*r, cloud, widePositions ? wide->data() : nullptr,
                     wideColours ? colourValues->data() : nullptr, b);
        } else {
            if (!extraNames.insert(c.name).second)
                throw InputError(where, "field '" + c.name + "' appears twice");
            ExtraField& e = cloud.extras.emplace_back();
            e.name = c.name;
            if (c.type == ScalarType::Float64) {  // kept double (time stamps need it)
                e.isDouble = true;
                e.doubles.assign(n, 0.0);
                b.kind = Binding::Kind::Double;
                b.doubles = e.doubles.data();
            } else {
                e.values.assign(n, 0.0f);
                b.kind = Binding::Kind::Float;
                b.floats = e.values.data();
            }
        }
        bindings.push_back(b);
    }
    return bindings;
}

}  // namespace bde::io::detail
