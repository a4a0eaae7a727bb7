#pragma once
// The VTK triangles of core's meshes, converted once per mesh and kept while the mesh lives: a
// robot's links share their Mesh objects with every copy of the robot, so the New Hand wizard's
// preview, the main view after Finish (which opens the wizard's robot) and the wizard's worker
// thread, which converts a composed robot's meshes before the window's thread makes its actors,
// use one conversion. Thread-safe; an entry is never changed once made, so a polydata handed out
// may be rendered on the window's thread while a worker converts others.
#include "geometry/Mesh.h"
#include "model/RobotModel.h"

#include <vtkSmartPointer.h>

#include <cstddef>
#include <memory>

class vtkPolyData;

namespace graspbox::ui
{

/// toPolyData(*mesh) with smooth normals, from the cache when this mesh was converted before.
vtkSmartPointer<vtkPolyData> sharedPolyData(const std::shared_ptr<const Mesh>& mesh);

/// Converts every visual mesh of `model` into the cache (for a worker thread, before the window's
/// thread builds the model's actors).
void preparePolyData(const RobotModel& model);

/// Meshes with a conversion kept (for tests).
std::size_t polyDataCacheSize();

} // namespace graspbox::ui
