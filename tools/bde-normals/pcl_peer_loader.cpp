// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// pclNormals and flannNeighbours for bde-normals: they load the plug-in that holds them
// (pcl_peer.h) on their first call.
#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <string>

#include "bde/core/error.h"

#include "pcl_peer.h"

namespace bde::tool {

namespace {

// The folder of the running executable.
std::string executableDir() {
    char path[PATH_MAX];
    const ssize_t length = ::readlink("/proc/self/exe", path, sizeof path - 1);
    if (length <= 0) return ".";
    const std::string exe(path, static_cast<std::size_t>(length));
    return exe.substr(0, exe.rfind('/'));
}

// The plug-in beside the executable (the build tree) or in the installed library folder
// (BDE_PEER_FROM_BIN, relative to the installed executable's folder). Loaded once, never
// unloaded.
const PclPeer& peer() {
    static const PclPeer* loaded = [] {
        const std::string dir = executableDir();
        std::string tried;
        for (const std::string& path :
             {dir + "/bde-normals-pcl.so", dir + "/" BDE_PEER_FROM_BIN "/bde-normals-pcl.so"}) {
            if (void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL))
                if (void* symbol = ::dlsym(module, kPclPeerSymbol))
                    return static_cast<const PclPeer*>(symbol);
            tried += (tried.empty() ? "" : "; ") + std::string(::dlerror());
        }
        throw InternalError("cannot load the PCL plug-in of --compare-pcl and --backend flann (" +
                            tried + ")");
    }();
    return *loaded;
}

}  // namespace

void loadPclPeer() { peer(); }

void pclNormals(const std::vector<float>& xyz, std::size_t k, float radius, int threads,
                std::vector<float>& normals, std::vector<float>& curvature) {
    peer().normals(xyz, k, radius, threads, normals, curvature);
}

void flannNeighbours(const std::vector<float>& xyz, std::size_t k, float radius, int threads,
                     std::vector<std::size_t>& offsets, std::vector<std::uint32_t>& neighbours) {
    peer().neighbours(xyz, k, radius, threads, offsets, neighbours);
}

}  // namespace bde::tool
