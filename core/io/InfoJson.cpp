#include "io/InfoJson.h"

#include "io/JsonValues.h"

#include <nlohmann/json.hpp>

namespace graspbox
{

std::string toJson(const InfoReport& r)
{
  nlohmann::json j;
  j["robot"] = { { "name", r.robotName }, { "file", r.robotFile } };
  if (!r.armFile.empty())
  {
    j["robot"]["arm_file"] = r.armFile;
    j["robot"]["mount_link"] = r.mountLink;
  }
  j["robot"]["floating"] = r.floating;
  if (!r.handFile.empty())
    j["hand_file"] = r.handFile;
  if (!r.sceneFile.empty())
    j["scene_file"] = r.sceneFile;
  j["dof"] = r.dof;
  j["independent_dof"] = r.independentDof;
  j["joints"] = nlohmann::json::array();
  for (const JointInfo& ji : r.joints)
  {
    nlohmann::json o = { { "name", ji.name }, { "type", ji.type }, { "lower", ji.lower },
      { "upper", ji.upper }, { "velocity", ji.velocity } };
    if (!ji.mimic.empty())
      o["mimic"] = { { "joint", ji.mimic }, { "multiplier", ji.multiplier },
        { "offset", ji.offset } };
    j["joints"].push_back(o);
  }
  j["links"] = r.links;
  j["styles"] = r.styles;
  if (r.object)
  {
    const ObjectInfo& o = *r.object;
    j["object"] = { { "name", o.name }, { "triangles", o.triangles }, { "area", o.area },
      { "volume", o.volume }, { "mass", o.mass }, { "closed", o.closed },
      { "center_of_mass", vectorJson(o.centerOfMass) },
      { "bounds", { { "min", vectorJson(o.boundsMin) }, { "max", vectorJson(o.boundsMax) } } },
      { "pose", poseJson(o.pose) }, { "placed_on_support", o.placed } };
    if (!o.support.empty())
    {
      j["object"]["support"] = o.support;
      j["object"]["rest"] = o.rest;
      j["object"]["rest_poses"] = nlohmann::json::array();
      for (std::size_t i = 0; i < o.restPoses.size(); ++i)
      {
        nlohmann::json rp = poseJson(o.restPoses[i]);
        rp["com_height"] = o.restHeights[i];
        j["object"]["rest_poses"].push_back(rp);
      }
    }
  }
  j["initial_posture_collision_free"] = r.initialPostureCollisionFree;
  j["collisions"] = nlohmann::json::array();
  for (const auto& [a, b] : r.collisions)
    j["collisions"].push_back({ a, b });
  return j.dump(2) + "\n";
}

} // namespace graspbox
