#include "widgets/PickInfo.h"

#include "model/Kinematics.h"

#include <QStringList>

#include <cmath>

namespace graspbox::ui
{

namespace
{

QString vec(const Eigen::Vector3d& v, double scale = 1.0, int decimals = 3)
{
  return QString("(%1, %2, %3)")
    .arg(v.x() * scale, 0, 'f', decimals)
    .arg(v.y() * scale, 0, 'f', decimals)
    .arg(v.z() * scale, 0, 'f', decimals);
}

} // namespace

QString pickSummary(const PickResult& pick)
{
  const QString name = QString::fromStdString(pick.name);
  switch (pick.kind)
  {
    case PickResult::Kind::None:
      return "nothing";
    case PickResult::Kind::Link:
      return "link " + name;
    case PickResult::Kind::Object:
      return "object " + name;
    case PickResult::Kind::Ocp:
      return "OCP " + name;
    case PickResult::Kind::Grc:
      return "GRC of style " + name;
    case PickResult::Kind::Environment:
      return "environment link " + name;
    case PickResult::Kind::PalmPose:
      return "nominal palm pose: " + name;
  }
  return {};
}

QString pickDetails(const PickResult& pick, const Workspace& ws, const Eigen::VectorXd& q)
{
  if (pick.kind == PickResult::Kind::None)
    return {};
  QStringList lines{ pickSummary(pick) };
  switch (pick.kind)
  {
    case PickResult::Kind::Link:
      if (ws.robot && pick.index >= 0 && pick.index < static_cast<int>(ws.robot->links().size()))
      {
        const RobotModel& robot = *ws.robot;
        const Link& link = robot.link(pick.index);
        lines << QString("mass %1 kg").arg(link.mass, 0, 'g', 4);
        if (link.parentJoint >= 0)
        {
          const Joint& j = robot.joint(link.parentJoint);
          QString joint = QString("parent joint %1").arg(QString::fromStdString(j.name));
          if (j.variable >= 0 && j.variable < q.size())
            joint += j.type == JointType::Prismatic
              ? QString(" at %1 mm").arg(q[j.variable] * 1000, 0, 'f', 1)
              : QString(" at %1 deg").arg(q[j.variable] * 180 / M_PI, 0, 'f', 1);
          if (j.isMimic())
            joint += " (mimic)";
          lines << joint;
        }
        if (q.size() == robot.dof())
          lines << "origin " + vec(linkPose(robot, q, pick.index).translation()) + " m";
        if (ws.hand && ws.hand->palmLinkIndex == pick.index)
          lines << "the palm link (GRC frame parent)";
      }
      break;
    case PickResult::Kind::Object:
      if (ws.object)
      {
        lines << QString("mass %1 kg").arg(ws.object->mass, 0, 'g', 4);
        lines << "position " + vec(ws.object->pose.translation()) + " m";
        if (!ws.objectFile.empty())
          lines << "file " + QString::fromStdString(ws.objectFile);
      }
      break;
    case PickResult::Kind::Ocp:
    case PickResult::Kind::Grc:
    {
      const bool grc = pick.kind == PickResult::Kind::Grc;
      lines << QString("centre %1 m").arg(vec(pick.boxPose.translation()));
      lines
        << QString("edges %1 %2 mm").arg(grc ? "e_r" : "e_o").arg(vec(pick.boxEdges, 1000.0, 1));
      if (grc && ws.hand)
        if (const GraspStyle* s = ws.hand->style(QString::fromStdString(pick.name).toInt()))
          lines << QString("style %1 %2 (%3), m_max %4 kg")
                     .arg(s->id)
                     .arg(QString::fromStdString(s->name))
                     .arg(graspTypeName(s->type))
                     .arg(s->m_max);
      break;
    }
    case PickResult::Kind::PalmPose:
      lines << "palm at " + vec(pick.boxPose.translation()) + " m";
      break;
    case PickResult::Kind::Environment:
    case PickResult::Kind::None:
      break;
  }
  lines << "picked at " + vec(pick.point) + " m";
  return lines.join("\n");
}

} // namespace graspbox::ui
