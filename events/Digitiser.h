#pragma once
// Digitiser: turns the MC clusters of an imported event into VELO-PIX raw banks with the real
// geometry. Each cluster becomes a connected set of pixels whose binary centroid (the LHCb
// cluster position formula, see VeloGeometry) gives back its position: the JSON positions are
// themselves centroids of a few pixels, so for each cluster the smallest pixel count n whose
// 1/n grid reproduces the position is found, and a compact shape of n pixels with the needed
// column and row sums (mod n) is translated into place. Pixels are packed into SPs with the
// isolation flag, and every pixel keeps a truth link to its MC cluster.
#include <array>
#include <cstdint>
#include <vector>

#include "events/Event.h"
#include "events/Geometry.h"

namespace velobench {

struct DigitiserOptions {
  int maxPixelsPerCluster = 8;
  float positionToleranceMm = 0.0012f;  // JSON positions are rounded to 1 um
};

struct DigitiserStats {
  std::size_t clusters = 0;
  std::size_t outsideSensors = 0;     // no sensor of the module holds the cluster
  std::size_t pixels = 0;
  std::size_t pixelCollisions = 0;    // pixels claimed by two MC clusters
  std::size_t superPixels = 0;
  std::size_t isolatedSuperPixels = 0;
};

class Digitiser {
public:
  explicit Digitiser(const VeloGeometry& geometry, DigitiserOptions options = {});

  // Fills ev.banks and ev.truth.pixelLinks from ev.truth.clusters.
  void digitise(Event& ev, DigitiserStats* stats = nullptr) const;

  // The sensor of `module` whose plane and area hold the global point, or -1.
  int findSensor(int module, Point3 global) const;

  using Shape = std::vector<std::array<int, 2>>;  // (column, row) offsets
  // A compact connected shape of n pixels whose column and row sums are congruent to
  // (a, b) mod n, or nullptr when none exists.
  const Shape* shapeFor(int n, int a, int b) const;

private:
  const VeloGeometry& m_geometry;
  DigitiserOptions m_options;
  // m_shapes[n][a * n + b]: index into m_shapeStore, -1 when none.
  std::vector<std::vector<int>> m_shapes;
  std::vector<Shape> m_shapeStore;
};

}  // namespace velobench
