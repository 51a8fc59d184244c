// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-kdbuild as a user runs it: build, check, and refusals with exit code 2.
#include "test_support.h"

namespace bde {
namespace {

using test::dataPath;
using test::run;
using test::TempDir;

const std::string kKdbuild = test::toolPath("bde-kdbuild");

TEST(BdeKdbuild, BuildsAndChecksATree) {
    TempDir tmp;
    auto r = run(kKdbuild + " " + dataPath("bun0.pcd") + " -o " + tmp.file("b.kdt") + " --leaf 4");
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stderrText.find("397 surfels (radius: auto)"), std::string::npos) << r.stderrText;
    EXPECT_NE(r.stderrText.find("SAH cost"), std::string::npos);
    r = run(kKdbuild + " --check " + tmp.file("b.kdt") + " " + dataPath("bun0.pcd"));
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stderrText.find("valid, matches"), std::string::npos) << r.stderrText;
}

TEST(BdeKdbuild, RefusesATamperedOrMismatchedTree) {
    TempDir tmp;
    const std::string tree = tmp.file("b.kdt");
    ASSERT_EQ(run(kKdbuild + " " + dataPath("bun0.pcd") + " -o " + tree + " -q").exitCode, 0);
    // Another radius makes other surfels: the hash differs.
    auto r = run(kKdbuild + " " + dataPath("bun0.pcd") + " -o " + tmp.file("r.kdt") +
                 " --radius 0.01 -q");
    ASSERT_EQ(r.exitCode, 0);
    r = run(kKdbuild + " --check " + tmp.file("r.kdt") + " " + dataPath("bun0.pcd"));
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;  // the file records its radius
    r = run("cp " + dataPath("bun0.pcd") + " " + tmp.file("moved.pcd") +
            " && sed -i '12s/^0.005/0.006/' " + tmp.file("moved.pcd") + " && " + kKdbuild +
            " --check " + tree + " " + tmp.file("moved.pcd"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText,
              "bde-kdbuild: error: " + tree +
                  ": cloud: built over a different cloud (positions, normals or radii "
                  "differ); rebuild it with bde-kdbuild\n");
    r = run("printf 'X' | dd of=" + tree + " bs=1 seek=100 conv=notrunc 2>/dev/null; " + kKdbuild +
            " --check " + tree);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText, "bde-kdbuild: error: " + tree +
                                ": checksum: checksum mismatch: the file is corrupt\n");
}

TEST(BdeKdbuild, UsageErrorsExitOneAndBadCloudsTwo) {
    TempDir tmp;
    EXPECT_EQ(run(kKdbuild + " " + dataPath("bun0.pcd")).exitCode, 1);  // no -o
    EXPECT_EQ(
        run(kKdbuild + " " + dataPath("bun0.pcd") + " -o " + tmp.file("x.kdt") + " --radius big")
            .exitCode,
        1);
    EXPECT_EQ(run(kKdbuild + " " + dataPath("bun0.pcd") + " -o " + tmp.file("x.kdt") + " --leaf 0")
                  .exitCode,
              1);
    test::writeText(tmp.file("bad.xyz"), "1 2 3\n4 5\n");
    auto r = run(kKdbuild + " " + tmp.file("bad.xyz") + " -o " + tmp.file("x.kdt"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText, "bde-kdbuild: error: " + tmp.file("bad.xyz") +
                                ": line 2: point 2: z: expected a number, found end of line\n");
    EXPECT_EQ(tmp.entries(), std::vector<std::string>{"bad.xyz"});
}

}  // namespace
}  // namespace bde
