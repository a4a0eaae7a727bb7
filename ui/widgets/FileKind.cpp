#include "widgets/FileKind.h"

#include <QFile>
#include <QFileInfo>
#include <QStringList>

namespace graspbox::ui
{

FileKind fileKind(const QString& path)
{
  const QString name = QFileInfo(path).fileName().toLower();
  if (name.endsWith(".scene.yaml"))
    return FileKind::Scene;
  if (name.endsWith(".object.yaml"))
    return FileKind::Object;
  if (name.endsWith(".urdf"))
    return FileKind::Robot;
  static const QStringList meshes = { ".stl", ".obj", ".ply", ".off", ".dae", ".gltf", ".glb" };
  for (const QString& ext : meshes)
    if (name.endsWith(ext))
      return FileKind::Object;
  if (name.endsWith(".jsonl"))
    return FileKind::GraspSet;
  if (name.endsWith(".json"))
  {
    QFile f(path);
    if (f.open(QIODevice::ReadOnly) && f.read(65536).contains("\"grasps\""))
      return FileKind::GraspSet;
    return FileKind::Unknown;
  }
  if (name.endsWith(".yaml") || name.endsWith(".yml"))
  {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
      return FileKind::Unknown;
    const QByteArray head = f.read(8192);
    if (head.contains("graspbox_hand"))
      return FileKind::Hand;
    if (head.contains("graspbox_scene"))
      return FileKind::Scene;
    if (head.contains("graspbox_object") || head.contains("mesh:"))
      return FileKind::Object;
  }
  return FileKind::Unknown;
}

const char* fileKindName(FileKind kind)
{
  switch (kind)
  {
    case FileKind::Scene:
      return "scene";
    case FileKind::Robot:
      return "robot";
    case FileKind::Hand:
      return "hand";
    case FileKind::Object:
      return "object";
    case FileKind::GraspSet:
      return "grasp set";
    case FileKind::Unknown:
      break;
  }
  return "unknown";
}

} // namespace graspbox::ui
