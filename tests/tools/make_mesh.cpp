// make-mesh: writes a closed, manifold test mesh of about N triangles as text OFF, binary
// (little-endian) PLY and binary STL, for the loading benchmarks and the cost curve of
// docs/performance.md. The surface is a bumpy torus (a grid of nu × nv quads, two triangles
// each, wrapped both ways), so every size has the same shape and no borders; the files are
// the same bytes for the same N.
//
//   make-mesh N PREFIX      writes PREFIX.off, PREFIX.ply and PREFIX.stl
//
// Generated files belong in build/ (never committed).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct Grid {
  int nu = 0, nv = 0;  // quads around the ring and around the tube
  std::vector<float> xyz;                  // 3 per vertex, vertex u * nv + v
  std::vector<uint32_t> tri;               // 3 per triangle, outward winding
};

Grid make_torus(long n_triangles) {
  Grid g;
  const double quads = std::max(9.0, double(n_triangles) / 2.0);
  g.nv = std::max(3, int(std::lround(std::sqrt(quads / 3.0))));
  g.nu = std::max(3, int(std::lround(quads / g.nv)));
  const double pi = std::acos(-1.0), R = 1.0, r = 0.35;
  for (int u = 0; u < g.nu; ++u)
    for (int v = 0; v < g.nv; ++v) {
      const double a = 2 * pi * u / g.nu, b = 2 * pi * v / g.nv;
      const double rr = r * (1.0 + 0.12 * std::sin(7 * a) * std::cos(5 * b));
      g.xyz.push_back(float((R + rr * std::cos(b)) * std::cos(a)));
      g.xyz.push_back(float((R + rr * std::cos(b)) * std::sin(a)));
      g.xyz.push_back(float(rr * std::sin(b)));
    }
  auto id = [&](int u, int v) { return uint32_t((u % g.nu) * g.nv + (v % g.nv)); };
  for (int u = 0; u < g.nu; ++u)
    for (int v = 0; v < g.nv; ++v) {
      const uint32_t a = id(u, v), b = id(u + 1, v), c = id(u + 1, v + 1), d = id(u, v + 1);
      g.tri.insert(g.tri.end(), {a, b, c, a, c, d});
    }
  return g;
}

FILE* open_or_die(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror(path.c_str());
    std::exit(2);
  }
  return f;
}

void write_off(const Grid& g, const std::string& path) {
  FILE* f = open_or_die(path);
  std::fprintf(f, "OFF\n%zu %zu 0\n", g.xyz.size() / 3, g.tri.size() / 3);
  for (size_t i = 0; i < g.xyz.size(); i += 3)
    std::fprintf(f, "%.8g %.8g %.8g\n", g.xyz[i], g.xyz[i + 1], g.xyz[i + 2]);
  for (size_t i = 0; i < g.tri.size(); i += 3)
    std::fprintf(f, "3 %u %u %u\n", g.tri[i], g.tri[i + 1], g.tri[i + 2]);
  std::fclose(f);
}

void write_ply(const Grid& g, const std::string& path) {  // the host is little-endian
  FILE* f = open_or_die(path);
  std::fprintf(f,
               "ply\nformat binary_little_endian 1.0\nelement vertex %zu\nproperty float x\n"
               "property float y\nproperty float z\nelement face %zu\n"
               "property list uchar int vertex_indices\nend_header\n",
               g.xyz.size() / 3, g.tri.size() / 3);
  std::fwrite(g.xyz.data(), sizeof(float), g.xyz.size(), f);
  for (size_t i = 0; i < g.tri.size(); i += 3) {
    const unsigned char k = 3;
    std::fwrite(&k, 1, 1, f);
    std::fwrite(&g.tri[i], sizeof(uint32_t), 3, f);
  }
  std::fclose(f);
}

void write_stl(const Grid& g, const std::string& path) {
  FILE* f = open_or_die(path);
  char header[80] = "binary STL written by make-mesh";
  std::fwrite(header, 1, sizeof header, f);
  const uint32_t n = uint32_t(g.tri.size() / 3);
  std::fwrite(&n, 4, 1, f);
  for (size_t i = 0; i < g.tri.size(); i += 3) {
    float rec[12] = {0, 0, 0};  // normal left 0 (readers compute their own)
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = g.xyz[3 * g.tri[i + k] + c];
    const uint16_t attr = 0;
    std::fwrite(rec, sizeof(float), 12, f);
    std::fwrite(&attr, 2, 1, f);
  }
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make-mesh N PREFIX   (writes PREFIX.off, .ply, .stl)\n");
    return 2;
  }
  const long n = std::atol(argv[1]);
  if (n < 18 || n > (1L << 26)) {
    std::fprintf(stderr, "make-mesh: N must be 18 to 2^26 triangles\n");
    return 2;
  }
  const Grid g = make_torus(n);
  const std::string prefix = argv[2];
  write_off(g, prefix + ".off");
  write_ply(g, prefix + ".ply");
  write_stl(g, prefix + ".stl");
  std::printf("%s: %zu vertices, %zu triangles (%d x %d quads)\n", prefix.c_str(),
              g.xyz.size() / 3, g.tri.size() / 3, g.nu, g.nv);
  return 0;
}
