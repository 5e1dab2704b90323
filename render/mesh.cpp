#include "render/mesh.h"

#include <assimp/material.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <cmath>

#include "engine/base/numbers.h"

namespace liftplan {
namespace {

constexpr float kPiF = static_cast<float>(kPi);

void AddVertex(TriangleMesh& m, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  m.vertices.insert(m.vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}

// A quad a-b-c-d (counter-clockwise seen from outside) with one flat normal.
void AddQuad(TriangleMesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
             const Eigen::Vector3f& c, const Eigen::Vector3f& d) {
  const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
  const unsigned base = static_cast<unsigned>(m.VertexCount());
  for (const Eigen::Vector3f* p : {&a, &b, &c, &d}) AddVertex(m, *p, n);
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void OnePart(TriangleMesh& m) {
  m.parts.clear();
  m.parts.push_back({0, static_cast<int>(m.indices.size()), false, Eigen::Vector3f::Ones()});
}

}  // namespace

void TriangleMesh::Append(const TriangleMesh& other, const Eigen::Matrix3f& R,
                          const Eigen::Vector3f& p) {
  const unsigned base = static_cast<unsigned>(VertexCount());
  const int first_index = static_cast<int>(indices.size());
  for (int v = 0; v < other.VertexCount(); ++v) {
    const Eigen::Vector3f x = R * Eigen::Vector3f(&other.vertices[6 * v]) + p;
    const Eigen::Vector3f n = R * Eigen::Vector3f(&other.vertices[6 * v + 3]);
    AddVertex(*this, x, n);
  }
  for (unsigned i : other.indices) indices.push_back(base + i);
  for (Part part : other.parts) {
    part.first += first_index;
    parts.push_back(part);
  }
}

bool TriangleMesh::Bounds(Eigen::Vector3f& lo, Eigen::Vector3f& hi) const {
  if (vertices.empty()) return false;
  lo = hi = Eigen::Vector3f(&vertices[0]);
  for (int v = 1; v < VertexCount(); ++v) {
    const Eigen::Vector3f x(&vertices[6 * v]);
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return true;
}

TriangleMesh BoxMesh(const Eigen::Vector3f& size) {
  TriangleMesh m;
  const Eigen::Vector3f h = 0.5f * size;
  const auto P = [&](float sx, float sy, float sz) {
    return Eigen::Vector3f(sx * h.x(), sy * h.y(), sz * h.z());
  };
  AddQuad(m, P(1, -1, -1), P(1, 1, -1), P(1, 1, 1), P(1, -1, 1));      // +x
  AddQuad(m, P(-1, 1, -1), P(-1, -1, -1), P(-1, -1, 1), P(-1, 1, 1));  // -x
  AddQuad(m, P(1, 1, -1), P(-1, 1, -1), P(-1, 1, 1), P(1, 1, 1));      // +y
  AddQuad(m, P(-1, -1, -1), P(1, -1, -1), P(1, -1, 1), P(-1, -1, 1));  // -y
  AddQuad(m, P(-1, -1, 1), P(1, -1, 1), P(1, 1, 1), P(-1, 1, 1));      // +z
  AddQuad(m, P(-1, 1, -1), P(1, 1, -1), P(1, -1, -1), P(-1, -1, -1));  // -z
  OnePart(m);
  return m;
}

TriangleMesh CylinderMesh(float radius, float length, int segments) {
  TriangleMesh m;
  const float h = 0.5f * length;
  // Side: smooth normals.
  for (int i = 0; i <= segments; ++i) {
    const float a = 2.0f * kPiF * static_cast<float>(i % segments) / segments;
    const Eigen::Vector3f n(std::cos(a), std::sin(a), 0.0f);
    AddVertex(m, Eigen::Vector3f(radius * n.x(), radius * n.y(), -h), n);
    AddVertex(m, Eigen::Vector3f(radius * n.x(), radius * n.y(), h), n);
  }
  for (int i = 0; i < segments; ++i) {
    const unsigned a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
  }
  // Caps: flat.
  for (int cap = 0; cap < 2; ++cap) {
    const float z = cap == 0 ? -h : h;
    const Eigen::Vector3f n(0.0f, 0.0f, cap == 0 ? -1.0f : 1.0f);
    const unsigned centre = static_cast<unsigned>(m.VertexCount());
    AddVertex(m, Eigen::Vector3f(0.0f, 0.0f, z), n);
    for (int i = 0; i < segments; ++i) {
      const float a = 2.0f * kPiF * static_cast<float>(i) / segments;
      AddVertex(m, Eigen::Vector3f(radius * std::cos(a), radius * std::sin(a), z), n);
    }
    for (int i = 0; i < segments; ++i) {
      const unsigned a = centre + 1 + i, b = centre + 1 + (i + 1) % segments;
      if (cap == 0) {
        m.indices.insert(m.indices.end(), {centre, b, a});
      } else {
        m.indices.insert(m.indices.end(), {centre, a, b});
      }
    }
  }
  OnePart(m);
  return m;
}

TriangleMesh SphereMesh(float radius, int segments) {
  TriangleMesh m;
  const int rings = segments / 2;
  for (int r = 0; r <= rings; ++r) {
    const float theta = kPiF * static_cast<float>(r) / rings;
    for (int i = 0; i <= segments; ++i) {
      const float phi = 2.0f * kPiF * static_cast<float>(i) / segments;
      const Eigen::Vector3f n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      AddVertex(m, radius * n, n);
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int i = 0; i < segments; ++i) {
      const unsigned a = r * (segments + 1) + i, b = a + 1, c = a + segments + 1, d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
    }
  }
  OnePart(m);
  return m;
}

bool LoadMeshFile(const std::string& path, TriangleMesh& mesh, std::string& error) {
  Assimp::Importer importer;
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 35.0f);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mNumMeshes == 0) {
    error = "cannot read mesh '" + path +
            "': " + (scene == nullptr ? std::string(importer.GetErrorString()) : "no meshes in it");
    return false;
  }
  mesh = TriangleMesh();
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh* am = scene->mMeshes[k];
    if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !am->HasNormals()) continue;
    TriangleMesh::Part part;
    part.first = static_cast<int>(mesh.indices.size());
    const unsigned base = static_cast<unsigned>(mesh.VertexCount());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      const aiVector3D& n = am->mNormals[v];
      AddVertex(mesh, Eigen::Vector3f(p.x, p.y, p.z), Eigen::Vector3f(n.x, n.y, n.z));
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int i = 0; i < 3; ++i) mesh.indices.push_back(base + face.mIndices[i]);
    }
    part.count = static_cast<int>(mesh.indices.size()) - part.first;
    if (am->mMaterialIndex < scene->mNumMaterials) {
      const aiMaterial* material = scene->mMaterials[am->mMaterialIndex];
      aiColor3D kd;
      const aiString name = material->GetName();
      if (std::string(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME &&
          material->Get(AI_MATKEY_COLOR_DIFFUSE, kd) == AI_SUCCESS) {
        part.has_colour = true;
        part.colour = Eigen::Vector3f(kd.r, kd.g, kd.b);
      }
    }
    if (part.count > 0) mesh.parts.push_back(part);
  }
  if (mesh.indices.empty()) {
    error = "cannot read mesh '" + path + "': it has no triangles";
    return false;
  }
  return true;
}

}  // namespace liftplan
