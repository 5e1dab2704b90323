// Triangle meshes for drawing: generated solids (box, cylinder, sphere) and files loaded through
// assimp (OBJ, STL, glTF). Positions in metres in the body frame, as modelled.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace liftplan {

struct TriangleMesh {
  // One range of triangles with its own colour from the file's material, or none (the body's
  // colour is used).
  struct Part {
    int first = 0;  // index into `indices`
    int count = 0;  // number of indices
    bool has_colour = false;
    Eigen::Vector3f colour = Eigen::Vector3f::Ones();  // linear 0..1
  };
  std::vector<float> vertices;  // interleaved x, y, z, nx, ny, nz
  std::vector<unsigned> indices;
  std::vector<Part> parts;

  int VertexCount() const { return static_cast<int>(vertices.size() / 6); }
  // Appends another mesh moved by (R, p), as one more part (its own parts kept).
  void Append(const TriangleMesh& other, const Eigen::Matrix3f& R, const Eigen::Vector3f& p);
  // Axis-aligned bounds of the vertices; false for an empty mesh.
  bool Bounds(Eigen::Vector3f& lo, Eigen::Vector3f& hi) const;
};

// Solids centred at the origin. Cylinders and discs have their axis along z.
TriangleMesh BoxMesh(const Eigen::Vector3f& size);
TriangleMesh CylinderMesh(float radius, float length, int segments);
TriangleMesh SphereMesh(float radius, int segments);

// Loads a mesh file through assimp: triangulated, with normals generated where the file has none
// (smooth across edges below 35 deg, so a box stays sharp and a cylinder round). Materials with
// a diffuse colour give coloured parts. On failure returns false and says why.
bool LoadMeshFile(const std::string& path, TriangleMesh& mesh, std::string& error);

}  // namespace liftplan
