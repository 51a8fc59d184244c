// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The tree file: a round trip keeps every node and index; truncated, tampered, foreign
// and mismatched files are refused with a message that says which.
#include "bde/kdtree/tree_file.h"

#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "bde/core/error.h"

namespace bde::kdtree {
namespace {

struct Fixture {
    std::vector<float> centers, normals, radii;
    SurfelView view;
    SurfelTree tree;
    TreeFileInfo info;
    explicit Fixture(std::size_t n = 500) {
        std::mt19937 rng(2);
        std::uniform_real_distribution<float> u(-1, 1);
        for (std::size_t i = 0; i < n; ++i) {
            centers.insert(centers.end(), {u(rng), u(rng), u(rng)});
            Eigen::Vector3f nrm = Eigen::Vector3f(u(rng), u(rng), u(rng)).normalized();
            normals.insert(normals.end(), {nrm.x(), nrm.y(), nrm.z()});
            radii.push_back(0.05f);
        }
        view = {centers.data(), normals.data(), radii.data(), 0.0f, n, SurfelShape::Disc};
        tree = buildSurfelTree(view, {});
        info = {SurfelShape::Disc, n, hashSurfels(view), std::numeric_limits<float>::quiet_NaN(),
                tree.bounds};
    }
};

std::string errorOf(std::string_view bytes) {
    TreeFileInfo info;
    try {
        decodeSurfelTree(bytes, "t.kdt", info);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(TreeFile, RoundTripKeepsEveryNodeAndIndex) {
    Fixture f;
    std::string bytes = encodeSurfelTree(f.tree, f.info);
    TreeFileInfo info;
    SurfelTree back = decodeSurfelTree(bytes, "t.kdt", info);
    attachSurfels(back, f.view);
    ASSERT_EQ(back.nodes.size(), f.tree.nodes.size());
    EXPECT_EQ(std::memcmp(back.nodes.data(), f.tree.nodes.data(), back.nodes.size() * 8), 0);
    EXPECT_EQ(back.indices, f.tree.indices);
    EXPECT_EQ(back.bounds.min(), f.tree.bounds.min());
    EXPECT_EQ(back.options.maxDepth, f.tree.options.maxDepth);
    EXPECT_EQ(info.surfelHash, f.info.surfelHash);
    EXPECT_NO_THROW(checkTreeMatches(info, f.view, "t.kdt"));
    // Straight at surfel 0 along its normal: the same hit through both trees.
    Ray ray{f.view.center(0) + 3.0f * f.view.normal(0), -f.view.normal(0)};
    auto a = closestHit(f.tree, ray, 0, 10), b = closestHit(back, ray, 0, 10);
    ASSERT_TRUE(a.has_value());
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(a->surfel, b->surfel);
}

TEST(TreeFile, RefusesTruncatedTamperedAndForeignFiles) {
    Fixture f;
    std::string bytes = encodeSurfelTree(f.tree, f.info);
    EXPECT_EQ(errorOf(bytes.substr(0, 20)),
              "t.kdt: header: file of 20 bytes is too short for a BDE tree file");
    EXPECT_NE(errorOf(bytes.substr(0, bytes.size() - 4)).find("do not fill the file"),
              std::string::npos);
    std::string tampered = bytes;
    tampered[200] ^= 1;
    EXPECT_EQ(errorOf(tampered), "t.kdt: checksum: checksum mismatch: the file is corrupt");
    std::string foreign = bytes;
    foreign[0] = 'X';
    EXPECT_EQ(errorOf(foreign), "t.kdt: magic: not a BDE tree file (expected magic BDEKDTR)");
    std::string newer = bytes;
    newer[8] = 9;
    EXPECT_EQ(errorOf(newer),
              "t.kdt: version: tree file version 9, expected 1 (rebuild it with bde-kdbuild)");
}

TEST(TreeFile, RefusesFilesWhoseChecksumIsRightButWhoseClaimsAreNot) {
    // Tampered trees written with a correct checksum (re-encoded): each must be refused
    // before it can render a wrong picture.
    Fixture f;
    auto tampered = [&](auto change) {
        SurfelTree t = f.tree;
        change(t);
        return errorOf(encodeSurfelTree(t, f.info));
    };
    std::size_t interior = 0;
    while (f.tree.nodes[interior].isLeaf()) ++interior;
    EXPECT_EQ(tampered([&](SurfelTree& t) {
                  const KdNode n = t.nodes[interior];
                  t.nodes[interior] = KdNode::interior(n.axis(), 1e30f, n.aboveChild());
              }),
              "t.kdt: node " + std::to_string(interior) +
                  ": split outside its node's box (the bounds or the splits were changed)");
    // Bounds shrunk below the root's split, or moved away entirely.
    EXPECT_NE(tampered([](SurfelTree& t) {
                  t.bounds = Eigen::AlignedBox3f(t.bounds.min(),
                                                 t.bounds.min() + Eigen::Vector3f::Constant(1e-3f));
              }).find("split outside its node's box"),
              std::string::npos);
    EXPECT_EQ(tampered([](SurfelTree& t) { t.bounds.min().x() = NAN; }),
              "t.kdt: bounds: the tree's bounds are not a box");
    // An index duplicated over another: that surfel is in no leaf any more.
    std::string duplicated = tampered([](SurfelTree& t) {
        const std::uint32_t lost = t.indices[0];
        for (auto& i : t.indices)
            if (i == lost) i = t.indices[0] == lost ? (lost + 1) % 500 : t.indices[0];
    });
    EXPECT_NE(duplicated.find("is in no leaf"), std::string::npos) << duplicated;
    // Bounds grown on one side keep every split inside but must still hold every centre:
    // checked when the tree meets its surfels.
    SurfelTree moved = f.tree;
    moved.bounds.min().x() = moved.bounds.max().x() - 1e-6f;  // no split below: still a box
    TreeFileInfo info;
    const std::string bytes = encodeSurfelTree(moved, f.info);
    const std::string decoded = errorOf(bytes);
    if (decoded.empty()) {
        decodeSurfelTree(bytes, "t.kdt", info);
        EXPECT_THROW(checkTreeMatches(info, f.view, "t.kdt"), InputError);
    } else {
        EXPECT_NE(decoded.find("split outside"), std::string::npos) << decoded;
    }
    // The untampered tree passes every check.
    EXPECT_EQ(errorOf(encodeSurfelTree(f.tree, f.info)), "");
    decodeSurfelTree(encodeSurfelTree(f.tree, f.info), "t.kdt", info);
    EXPECT_NO_THROW(checkTreeMatches(info, f.view, "t.kdt"));
}

TEST(TreeFile, BoundsThatLeaveOutASurfelAreRefusedWithTheSurfels) {
    // A one-leaf tree has no split to betray a changed box: the surfels do.
    Fixture f(5);
    SurfelTree t = f.tree;
    ASSERT_EQ(t.nodes.size(), 1u);
    t.bounds = Eigen::AlignedBox3f(Eigen::Vector3f::Constant(5), Eigen::Vector3f::Constant(6));
    TreeFileInfo info;
    decodeSurfelTree(encodeSurfelTree(t, f.info), "t.kdt", info);
    try {
        checkTreeMatches(info, f.view, "t.kdt");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "t.kdt: bounds: the tree's bounds leave out surfel 0");
    }
}

TEST(TreeFile, RefusesATreeBuiltOverOtherSurfels) {
    Fixture f;
    std::string bytes = encodeSurfelTree(f.tree, f.info);
    TreeFileInfo info;
    decodeSurfelTree(bytes, "t.kdt", info);
    f.centers[10] += 1e-3f;  // one surfel moved
    try {
        checkTreeMatches(info, f.view, "t.kdt");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "t.kdt: cloud: built over a different cloud (positions, normals or "
                     "radii differ); rebuild it with bde-kdbuild");
    }
    Fixture g(400);
    EXPECT_THROW(checkTreeMatches(info, g.view, "t.kdt"), InputError);
}

TEST(TreeFile, PointTreesRoundTripAndAreTellableFromSurfelTrees) {
    Fixture f(3000);
    PointTree tree = buildPointTree(f.centers.data(), 3000);
    std::string bytes = encodePointTree(tree, 3000, hashPoints(f.centers.data(), 3000));
    PointTreeFileInfo info;
    PointTree back = decodePointTree(bytes, "p.kdt", info);
    attachPoints(back, info, f.centers.data(), 3000, "p.kdt");
    EXPECT_EQ(back.indices, tree.indices);
    EXPECT_EQ(back.leafPoints, tree.leafPoints);
    EXPECT_EQ(back.depth, tree.depth);
    std::uint32_t a[8], b[8];
    float da[8], db[8];
    ASSERT_EQ(knnSearch(tree, &f.centers[30], 8, a, da), 8u);
    ASSERT_EQ(knnSearch(back, &f.centers[30], 8, b, db), 8u);
    EXPECT_EQ(std::memcmp(a, b, sizeof a), 0);
    // Each kind refuses the other, and a moved point is noticed.
    EXPECT_EQ(errorOf(bytes),
              "t.kdt: kind: this is a point tree (for bde-normals --tree), not a surfel tree");
    try {
        decodePointTree(encodeSurfelTree(f.tree, f.info), "s.kdt", info);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(
            e.what(),
            "s.kdt: kind: this is a surfel tree (for bde-render --tree), not a point tree");
    }
    f.centers[0] += 1e-4f;
    EXPECT_THROW(attachPoints(back, info, f.centers.data(), 3000, "p.kdt"), InputError);
}

}  // namespace
}  // namespace bde::kdtree
