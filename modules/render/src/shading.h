// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a hit looks like to the integrators (private to render), the contract's Phong BRDF
// f = kd / pi + ks (m + 8) / (8 pi) max(0, n.h)^m (docs/scene-xml.md), and sampling it:
// the thesis's "importance" sampler (9.3.5) draws a bounce from the lobe mixture
// p(wi) = (1 - P_s) cos / pi + P_s p_phong(wi), P_s = the specular lobe's share of the
// mean albedo, the Phong lobe by its half vector with density (m + 1) / (2 pi) (n.h)^m
// (Walter et al. 2007, "Microfacet models for refraction", section 5.2; Blinn-Phong with
// the 1 / (4 wo.h) change of variables). The estimate f cos / p(wi) is unbiased for any
// such mixture; diffuse-only surfels keep today's cosine sampling, with no lobe choice.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "bde/core/object.h"

namespace bde::render::detail {

using Vec = Eigen::Vector3f;
constexpr float kPi = float(M_PI);
constexpr float kInvPi = float(1.0 / M_PI);

/// Unit vectors b1, b2 that complete the unit normal n to a right-handed orthonormal frame
/// (b1, b2, n), for sampling directions about n and points on a disc: b1 = n x a
/// normalised, a the y axis when |n.x| > 0.5 and the x axis otherwise, so that n x a is
/// never shorter than 1/2.
struct TangentFrame {
    Eigen::Vector3f b1, b2;
};
inline TangentFrame tangentFrame(const Eigen::Vector3f& n) {
    const Eigen::Vector3f a =
        std::abs(n.x()) > 0.5f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitX();
    const Eigen::Vector3f b1 = n.cross(a).normalized();
    return {b1, n.cross(b1)};
}

struct Surface {
    Vec p, n;  // n faces the incoming ray
    const Material* material;
    Vec albedo;  // kd: the material's diffuse or the point's colour
    std::uint32_t surfel;
    float radius;
};

/// f(wo, wi) for unit wo and wi on the normal's side.
inline Vec brdf(const Surface& f, const Vec& wo, const Vec& wi) {
    Vec value = f.albedo * kInvPi;
    const Material& m = *f.material;
    if (m.specular.squaredNorm() > 0) {
        const Vec h = (wo + wi).normalized();
        const float c = std::max(0.0f, f.n.dot(h));
        value += m.specular * ((m.phong + 8) / (8 * kPi) * std::pow(c, m.phong));
    }
    return value;
}

/// The probability of drawing the Phong lobe: its share of the surface's mean albedo.
inline float specularShare(const Surface& f) {
    const float ks = f.material->specular.mean(), kd = f.albedo.mean();
    return ks > 0 ? ks / (ks + std::max(kd, 0.0f)) : 0.0f;
}

/// The density (solid angle) of drawing wi from the Phong lobe's half-vector distribution.
inline float phongPdf(const Surface& f, const Vec& wo, const Vec& wi) {
    const Vec h = (wo + wi).normalized();
    const float cosH = f.n.dot(h), woH = wo.dot(h);
    if (!(cosH > 0 && woH > 0)) return 0.0f;
    const float m = f.material->phong;
    return (m + 1) / (2 * kPi) * std::pow(cosH, m) / (4 * woH);
}

/// The density (solid angle) of the bounce sampler's direction wi: the lobe mixture.
inline float bouncePdf(const Surface& f, const Vec& wo, const Vec& wi) {
    const float cosine = std::max(0.0f, f.n.dot(wi)), ps = specularShare(f);
    const float diffuse = cosine * kInvPi;
    return ps > 0 ? (1 - ps) * diffuse + ps * phongPdf(f, wo, wi) : diffuse;
}

/// A cosine-distributed direction about n (Malley's method: a uniform disc point lifted
/// to the hemisphere).
inline Vec cosineDirection(const Vec& n, float u1, float u2) {
    const float r = std::sqrt(u1), phi = 2 * kPi * u2;
    const TangentFrame frame = tangentFrame(n);
    return (r * std::cos(phi)) * frame.b1 + (r * std::sin(phi)) * frame.b2 +
           std::sqrt(std::max(0.0f, 1 - u1)) * n;
}

/// wo mirrored about a half vector drawn with density (m + 1) / (2 pi) (n.h)^m.
inline Vec phongDirection(const Surface& f, const Vec& wo, float u1, float u2) {
    const float cosH = std::pow(u1, 1 / (f.material->phong + 1));
    const float sinH = std::sqrt(std::max(0.0f, 1 - cosH * cosH)), phi = 2 * kPi * u2;
    const TangentFrame frame = tangentFrame(f.n);
    const Vec h =
        (sinH * std::cos(phi)) * frame.b1 + (sinH * std::sin(phi)) * frame.b2 + cosH * f.n;
    return 2 * wo.dot(h) * h - wo;
}

}  // namespace bde::render::detail
