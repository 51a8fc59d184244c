// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "embree_discs.h"

#ifdef BDE_HAVE_EMBREE

#include "bde/core/error.h"
#include "bde/core/timing.h"

namespace bde::bench {

namespace {

// The context a query passes to the filter: Embree's own first, then the surfel to skip.
struct IgnoringContext {
    RTCIntersectContext embree;
    std::uint32_t ignore;
};

void skipIgnored(const RTCFilterFunctionNArguments* args) {
    const auto* context = reinterpret_cast<const IgnoringContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i)
        if (args->valid[i] != 0 && RTCHitN_primID(args->hit, args->N, i) == context->ignore)
            args->valid[i] = 0;
}

IgnoringContext contextIgnoring(std::uint32_t ignore) {
    IgnoringContext c;
    rtcInitIntersectContext(&c.embree);
    c.embree.filter = ignore == UINT32_MAX ? nullptr : skipIgnored;
    c.ignore = ignore;
    return c;
}

RTCRay embreeRay(const Ray& r, float tMin, float tMax) {
    RTCRay ray;
    ray.org_x = r.origin.x(), ray.org_y = r.origin.y(), ray.org_z = r.origin.z();
    ray.dir_x = r.direction.x(), ray.dir_y = r.direction.y(), ray.dir_z = r.direction.z();
    ray.tnear = tMin, ray.tfar = tMax, ray.mask = 0xffffffffu, ray.flags = 0, ray.time = 0;
    return ray;
}

}  // namespace

EmbreeDiscs::EmbreeDiscs(const SurfelView& surfels) {
    if (surfels.shape != SurfelShape::Disc)
        throw InternalError("EmbreeDiscs: the surfels must be discs");
    device_.reset(rtcNewDevice(nullptr));
    if (!device_) throw InternalError("Embree: rtcNewDevice failed");
    const auto start = Clock::now();
    scene_.reset(rtcNewScene(device_.get()));
    rtcSetSceneFlags(scene_.get(), RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    RTCGeometry geometry = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_ORIENTED_DISC_POINT);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 16, surfels.count));
    auto* normals = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_NORMAL, 0, RTC_FORMAT_FLOAT3, 12, surfels.count));
    for (std::size_t i = 0; i < surfels.count; ++i) {
        for (int a = 0; a < 3; ++a) vertices[4 * i + a] = surfels.centers[3 * i + a];
        vertices[4 * i + 3] = surfels.radius(i);
        for (int a = 0; a < 3; ++a) normals[3 * i + a] = surfels.normals[3 * i + a];
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_.get(), geometry);
    rtcReleaseGeometry(geometry);  // the scene holds it now
    rtcCommitScene(scene_.get());
    buildSeconds_ = secondsSince(start);
}

std::optional<Hit> EmbreeDiscs::closest(const Ray& ray, float tMin, float tMax,
                                        std::uint32_t ignore) const {
    IgnoringContext context = contextIgnoring(ignore);
    RTCRayHit rh;
    rh.ray = embreeRay(ray, tMin, tMax);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_.get(), &context.embree, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return Hit{rh.ray.tfar, rh.hit.primID};
}

bool EmbreeDiscs::occluded(const Ray& ray, float tMin, float tMax, std::uint32_t ignore) const {
    IgnoringContext context = contextIgnoring(ignore);
    RTCRay r = embreeRay(ray, tMin, tMax);
    rtcOccluded1(scene_.get(), &context.embree, &r);
    return r.tfar < 0;
}

}  // namespace bde::bench

#endif
