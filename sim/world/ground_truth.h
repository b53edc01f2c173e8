#pragma once
// The simulator's ground truth as JSON: true poses, who touches whom and how hard, what the
// human holds and does. Tests and metrics read it; the engine never does.

#include <Eigen/Geometry>
#include <QJsonObject>

namespace handover::sim {

class SimWorld;

QJsonObject groundTruthJson(const SimWorld& world);

/// Helpers for the JSON shape used throughout: poses as {"p": [x,y,z], "q": [w,x,y,z]} in m.
QJsonObject poseJson(const Eigen::Isometry3d& T);

}  // namespace handover::sim
