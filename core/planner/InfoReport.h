#pragma once
// What `graspbox-cli info` reports of a workspace (the report and its JSON document:
// io/InfoJson.h), made from a loaded workspace, and its text form.
#include "io/InfoJson.h"
#include "planner/Workspace.h"

#include <string>

namespace graspbox
{

/// Throws GeometryError when the object cannot bound a solid.
InfoReport makeInfoReport(const Workspace& ws);
std::string toText(const InfoReport& report);

} // namespace graspbox
