#include "app/profile.h"

#include <QFile>
#include <QTextStream>
#include <cmath>
#include <opencv2/core.hpp>

#include "config/yaml_file.h"

namespace visgrasp::app {

namespace {
// Section name of the desired features: not a parameter family, so ParamSet::loadFile skips it.
constexpr char kSection[] = "desired_features";

void writeSet(QTextStream& out, const char* name, const Eigen::Vector4d& f, double tilt) {
  if (!f.allFinite()) return;
  out << "   " << name << ": [ " << QString::number(f[0], 'g', 10) << ", "
      << QString::number(f[1], 'g', 10) << ", " << QString::number(f[2], 'g', 10) << ", "
      << QString::number(f[3], 'g', 10) << " ]\n";
  out << "   " << name << "_tilt: " << QString::number(tilt, 'g', 10) << "\n";
}

bool readSet(const cv::FileNode& section, const std::string& name, Eigen::Vector4d* f, double* tilt,
             const QString& path, QString* error) {
  const cv::FileNode n = section[name];
  f->setConstant(NAN);
  if (n.empty()) return true;
  if (!n.isSeq() || n.size() != 4) {
    *error = QObject::tr("%1: %2.%3 must be a list of 4 pixel coordinates [u1, v1, u2, v2]")
                 .arg(path, kSection, QString::fromStdString(name));
    return false;
  }
  for (int i = 0; i < 4; ++i) (*f)[i] = double(n[i]);
  if (!f->allFinite()) {
    *error = QObject::tr("%1: %2.%3 holds a value that is not a number")
                 .arg(path, kSection, QString::fromStdString(name));
    return false;
  }
  const cv::FileNode t = section[name + "_tilt"];
  *tilt = t.empty() ? 0.0 : double(t);
  return true;
}
}  // namespace

const std::vector<std::string>& profilePrefixes() {
  static const std::vector<std::string> p = {"far.", "near.", "control.", "behavior.", "grasp."};
  return p;
}

bool saveProfile(const QString& path, const ParamSet& params, const DesiredFeatures& desired,
                 QString* error) {
  try {
    params.saveFile(path.toStdString(), profilePrefixes());
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  QFile f(path);
  if (!f.open(QIODevice::Append | QIODevice::Text)) {
    *error = QObject::tr("%1: cannot append the desired features (%2)").arg(path, f.errorString());
    return false;
  }
  QTextStream out(&f);
  out << "# desired features (px, from the top-left pixel) and camera tilt at capture (rad)\n";
  out << kSection << ":\n";
  writeSet(out, "far", desired.far, desired.far_tilt);
  writeSet(out, "near", desired.near, desired.near_tilt);
  if (!desired.hasFar() && !desired.hasNear()) out << "   none: 0\n";
  out.flush();
  if (f.error() != QFile::NoError) {
    *error = QObject::tr("%1: write failed (%2)").arg(path, f.errorString());
    return false;
  }
  return true;
}

bool loadProfile(const QString& path, ParamSet* params, DesiredFeatures* desired, QString* error) {
  ParamSet next = *params;
  try {
    next.loadFile(path.toStdString());
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  DesiredFeatures d;
  try {
    cv::FileStorage fs = openYamlFile(path.toStdString());  // the file parsed above
    const cv::FileNode section = fs[kSection];
    if (!section.empty()) {
      if (!readSet(section, "far", &d.far, &d.far_tilt, path, error)) return false;
      if (!readSet(section, "near", &d.near, &d.near_tilt, path, error)) return false;
    }
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  *params = next;
  *desired = d;
  return true;
}

}  // namespace visgrasp::app
