// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// A PCL program that switches to BDE's normal estimation by changing one type
// (pcl::NormalEstimationOMP -> bde::pcl::NormalEstimation), then checks the two agree.
//   pcl_normals FILE.pcd [K]
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <pcl/console/print.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "bde/pcl/normal_estimation.h"

int main(int argc, char** argv) {
    if (argc != 2 && argc != 3) {
        std::fprintf(stderr, "usage: pcl_normals FILE.pcd [K]\n");
        return 1;
    }
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    if (pcl::io::loadPCDFile(argv[1], *cloud) != 0) return 2;
    const int k = argc == 3 ? std::atoi(argv[2]) : 16;

    bde::pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ours;  // was pcl::NormalEstimationOMP
    ours.setInputCloud(cloud);
    ours.setKSearch(k);
    pcl::PointCloud<pcl::Normal> normals;
    ours.compute(normals);

    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> theirs;
    theirs.setInputCloud(cloud);
    theirs.setKSearch(k);
    pcl::PointCloud<pcl::Normal> reference;
    theirs.compute(reference);

    // The angle between the two lines, in double (a float dot product alone cannot tell
    // angles below 0.02 degrees apart). Points whose k-th and (k+1)-th neighbours are at
    // the same distance may legitimately differ: each library picks its own k.
    std::size_t close = 0;
    for (std::size_t i = 0; i < normals.size(); ++i) {
        const Eigen::Vector3d u = normals[i].getNormalVector3fMap().cast<double>();
        const Eigen::Vector3d v = reference[i].getNormalVector3fMap().cast<double>();
        const double degrees = std::atan2(u.cross(v).norm(), std::abs(u.dot(v))) * 180 / M_PI;
        close += degrees < 0.01;
    }
    std::printf("%zu normals from bde::pcl::NormalEstimation, within 0.01 degrees of PCL's at %zu\n",
                normals.size(), close);
    return 0;
}
