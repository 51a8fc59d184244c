// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The traversal of the surfel BVH (see surfel_bvh.h; its build is surfel_bvh_build.cpp):
// a node's four boxes tested with one set of SSE instructions, nearest child first, the
// leaves' surfels four at a time (bvh_leaf_kernels.h).
#include <cmath>
#include <cstdint>
#include <optional>

#include "bde/core/check.h"
#include "bde/kdtree/surfel_bvh.h"

#include "bvh_leaf_kernels.h"
#include "bvh_shared.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace bde::kdtree {

namespace {

using detail::anyInLeaf;
using detail::closestInLeaf;
using detail::kInf;
using detail::kMaxBinaryDepth;
// pbrt-v3's gamma(3) (section 3.9.2): a box's interval [enter, leave] is widened to
// [enter (1 - 2 gamma(3)), leave (1 + 2 gamma(3))], so that rounding never culls a box
// the ray meets, nor one entered just before the closest hit so far (enter >= 0).
constexpr float kGamma3 = (3 * 0.5f * 1.1920929e-7f) / (1 - 3 * 0.5f * 1.1920929e-7f);
constexpr float kFarScale = 1.0f + 2.0f * kGamma3, kNearScale = 1.0f - 2.0f * kGamma3;

// A ray prepared for box tests: origin, reciprocal direction, and per axis where in a
// node the near and far planes of its boxes are (the upper ones are near for a ray
// running towards lower coordinates).
struct BoxRay {
    float origin[3], invDir[3];
    std::size_t nearPlanes[3], farPlanes[3];  // byte offsets into a BvhNode
    explicit BoxRay(const Ray& r) {
        for (int a = 0; a < 3; ++a) {
            origin[a] = r.origin[a];
            invDir[a] = 1.0f / r.direction[a];
            const std::size_t lower = offsetof(BvhNode, lower) + a * sizeof(BvhNode::lower[0]);
            const std::size_t upper = offsetof(BvhNode, upper) + a * sizeof(BvhNode::upper[0]);
            nearPlanes[a] = std::signbit(invDir[a]) ? upper : lower;
            farPlanes[a] = std::signbit(invDir[a]) ? lower : upper;
        }
    }
    const float* nearPlane(const BvhNode& node, int axis) const {
        return reinterpret_cast<const float*>(reinterpret_cast<const char*>(&node) +
                                              nearPlanes[axis]);
    }
    const float* farPlane(const BvhNode& node, int axis) const {
        return reinterpret_cast<const float*>(reinterpret_cast<const char*>(&node) +
                                              farPlanes[axis]);
    }
};

// The four children's entry distances into `tNear` and a bit per child the ray meets
// within (tMin, tMax). A zero direction component gives an infinite reciprocal and, with
// the origin on a box face, a NaN distance; minps and maxps return their second operand
// for a NaN, so each axis's distance is the first operand: a NaN axis leaves the interval
// as it was, and the box is not culled.
int hitChildren(const BvhNode& node, const BoxRay& r, float tMin, float tMax, float tNear[4]) {
#if defined(__SSE2__)
    __m128 enter = _mm_set1_ps(tMin), leave = _mm_set1_ps(tMax);
    for (int a = 0; a < 3; ++a) {
        const __m128 o = _mm_set1_ps(r.origin[a]), inv = _mm_set1_ps(r.invDir[a]);
        const __m128 nearPlane = _mm_load_ps(r.nearPlane(node, a));
        const __m128 farPlane = _mm_load_ps(r.farPlane(node, a));
        enter = _mm_max_ps(_mm_mul_ps(_mm_sub_ps(nearPlane, o), inv), enter);
        leave = _mm_min_ps(_mm_mul_ps(_mm_sub_ps(farPlane, o), inv), leave);
    }
    leave = _mm_mul_ps(leave, _mm_set1_ps(kFarScale));
    enter = _mm_mul_ps(enter, _mm_set1_ps(kNearScale));
    _mm_storeu_ps(tNear, enter);
    return _mm_movemask_ps(_mm_cmple_ps(enter, leave));
#else
    int mask = 0;
    for (int l = 0; l < 4; ++l) {
        float enter = tMin, leave = tMax;
        for (int a = 0; a < 3; ++a) {
            const float nearPlane = r.nearPlane(node, a)[l], farPlane = r.farPlane(node, a)[l];
            const float t0 = (nearPlane - r.origin[a]) * r.invDir[a];
            const float t1 = (farPlane - r.origin[a]) * r.invDir[a];
            enter = t0 > enter ? t0 : enter;  // maxps and minps, NaN as above
            leave = t1 < leave ? t1 : leave;
        }
        tNear[l] = enter * kNearScale;
        mask |= (tNear[l] <= leave * kFarScale) << l;
    }
    return mask;
#endif
}

// Nodes and leaves still to visit, with the distance at which the ray enters them.
struct Pending {
    std::uint32_t child, count;
    float t;
};
// Each visit takes one entry and adds at most four, and the collapsed depth is at most
// the binary depth (below kMaxBinaryDepth + 32).
constexpr int kStackSize = 3 * (kMaxBinaryDepth + 32) + 4;

// The nearest of the children in `mask` (at least one), to visit next; the others are
// pushed, farthest deepest, so that they are taken nearest first. A single child, the
// common case, touches no stack (as in Embree's traversal); of equal distances the
// higher lane comes first.
inline Pending nearestChild(const BvhNode& node, int mask, const float tNear[4], Pending* stack,
                            int& top) {
    int l = __builtin_ctz(unsigned(mask));
    mask &= mask - 1;
    Pending nearest{node.child[l], node.count[l], tNear[l]};
    if (!mask) return nearest;
    l = __builtin_ctz(unsigned(mask));
    mask &= mask - 1;
    Pending other{node.child[l], node.count[l], tNear[l]};
    if (other.t <= nearest.t) std::swap(nearest, other);
    if (!mask) {
        stack[top++] = other;
        return nearest;
    }
    // Three or four: sorted in place on the stack, then the nearest taken off its top.
    const int first = top;
    stack[top++] = other;
    stack[top++] = nearest;
    while (mask) {
        l = __builtin_ctz(unsigned(mask));
        mask &= mask - 1;
        const Pending c{node.child[l], node.count[l], tNear[l]};
        int k = top++;
        while (k > first && stack[k - 1].t < c.t) stack[k] = stack[k - 1], --k;
        stack[k] = c;
    }
    return stack[--top];
}

template <SurfelShape kShape>
std::optional<Hit> closestHitOf(const SurfelBvh& bvh, const Ray& ray, float tMin, float tMax,
                                std::uint32_t ignore) {
    if (bvh.nodes.empty()) return std::nullopt;
    const BoxRay boxRay(ray);
    const float* records = bvh.records.data();
    float best = tMax;
    std::uint32_t hit = UINT32_MAX;
    Pending stack[kStackSize];
    int top = 0;
    Pending p{0, 0, tMin};
    for (;;) {
        if (p.count > 0) {
            closestInLeaf<kShape>(records + SurfelBvh::kGroupFloats * p.child, p.count, ray, tMin,
                                  ignore, best, hit);
        } else {
            const BvhNode& node = bvh.nodes[p.child];
            float tNear[4];
            const int mask = hitChildren(node, boxRay, tMin, best, tNear);
            if (mask) {
                p = nearestChild(node, mask, tNear, stack, top);
                continue;
            }
        }
        do {  // the next entry not entered beyond the closest hit so far
            if (top == 0) goto done;
            p = stack[--top];
        } while (p.t > best);
    }
done:
    if (hit == UINT32_MAX) return std::nullopt;
    return Hit{best, hit};
}

template <SurfelShape kShape>
bool anyHitOf(const SurfelBvh& bvh, const Ray& ray, float tMin, float tMax, std::uint32_t ignore) {
    if (bvh.nodes.empty()) return false;
    const BoxRay boxRay(ray);
    const float* records = bvh.records.data();
    Pending stack[kStackSize];
    int top = 0;
    Pending p{0, 0, tMin};
    for (;;) {
        if (p.count > 0) {
            if (anyInLeaf<kShape>(records + SurfelBvh::kGroupFloats * p.child, p.count, ray, tMin,
                                  tMax, ignore))
                return true;
        } else {
            const BvhNode& node = bvh.nodes[p.child];
            float tNear[4];
            int mask = hitChildren(node, boxRay, tMin, tMax, tNear);
            if (mask) {  // visit the first child met next, the others later in any order
                int l = __builtin_ctz(unsigned(mask));
                p = {node.child[l], node.count[l], tNear[l]};
                for (mask &= mask - 1; mask; mask &= mask - 1) {
                    l = __builtin_ctz(unsigned(mask));
                    stack[top++] = {node.child[l], node.count[l], tNear[l]};
                }
                continue;
            }
        }
        if (top == 0) break;
        p = stack[--top];
    }
    return false;
}

}  // namespace

std::optional<Hit> closestHit(const SurfelBvh& bvh, const Ray& ray, float tMin, float tMax,
                              std::uint32_t ignore) {
    BDE_DCHECK(tMin >= 0);
    return bvh.shape == SurfelShape::Disc
               ? closestHitOf<SurfelShape::Disc>(bvh, ray, tMin, tMax, ignore)
               : closestHitOf<SurfelShape::Sphere>(bvh, ray, tMin, tMax, ignore);
}

bool anyHit(const SurfelBvh& bvh, const Ray& ray, float tMin, float tMax, std::uint32_t ignore) {
    return bvh.shape == SurfelShape::Disc
               ? anyHitOf<SurfelShape::Disc>(bvh, ray, tMin, tMax, ignore)
               : anyHitOf<SurfelShape::Sphere>(bvh, ray, tMin, tMax, ignore);
}

}  // namespace bde::kdtree
