#pragma once
// The mesh as loaded: an OpenMesh triangle mesh with double-precision points. Only scene/
// and the stage .cpp files that need mesh connectivity include this; stages consume the
// plain MeshGeometry of core/mesh_geometry.h.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace inkline {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

}  // namespace inkline
