#pragma once
// Conversions from core's geometry to VTK data.
#include "geometry/Mesh.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace graspbox::ui
{

/// The mesh as VTK triangles, with point normals for smooth shading (feature angle 40 degrees).
vtkSmartPointer<vtkPolyData> toPolyData(const Mesh& mesh, bool smoothNormals = true);
/// Eigen isometry to a VTK 4x4 matrix, as the user transform of an actor.
void toVtkMatrix(const Eigen::Isometry3d& T, double out[16]);

} // namespace graspbox::ui
