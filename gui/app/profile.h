#pragma once
// Tuning profiles: the tuning parameters (ParamSet::saveFile YAML) plus the desired features of
// both behaviours and the camera tilt at their capture, in one file.
#include <QString>

#include "behavior/arbiter.h"
#include "config/params.h"

namespace visgrasp::app {

// The parameter families a profile holds.
const std::vector<std::string>& profilePrefixes();

// Writes `params` (profile families) and `desired` to `path`. False with a message naming the file.
bool saveProfile(const QString& path, const ParamSet& params, const DesiredFeatures& desired,
                 QString* error);
// Reads a profile over `params` (keys present replace, others stay) and the desired features
// (sets absent from the file are left NaN). False with a message naming the file and the key.
bool loadProfile(const QString& path, ParamSet* params, DesiredFeatures* desired, QString* error);

}  // namespace visgrasp::app
