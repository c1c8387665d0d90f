#include "TubeTree.h"

#include <Eigen/Dense>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mrnav {

namespace {

std::string trimmed(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos)
    return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> words(const std::string& text)
{
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

bool number(const std::string& word, double& value)
{
  const char* end = word.data() + word.size();
  const auto [ptr, error] = std::from_chars(word.data(), end, value);
  return error == std::errc() && ptr == end && std::isfinite(value);
}

std::vector<double> numbers(const std::string& text, int line, const char* what)
{
  std::vector<double> values;
  for (const std::string& w : words(text)) {
    double v = 0.0;
    if (!number(w, v))
      throw std::invalid_argument("line " + std::to_string(line) + ": " + what + " '" + w +
                                  "' is not a number");
    values.push_back(v);
  }
  return values;
}

// One object's header as read so far.
struct Header
{
  std::string type;
  int id = -1, parentId = -1;
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d spacing = Eigen::Vector3d::Ones();
  std::vector<std::string> columns{ "x", "y", "z", "r" };
  long points = 0;
};

} // namespace

std::vector<TubeTreeTube> parseTubeTree(const std::string& text)
{
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      lines.push_back(line);
  }
  std::vector<TubeTreeTube> tubes;
  Header header;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const int lineNumber = static_cast<int>(n) + 1;
    const std::string line = trimmed(lines[n]);
    const auto equals = line.find('=');
    if (line.empty() || equals == std::string::npos)
      continue; // a stray row of an object type skipped
    const std::string key = trimmed(line.substr(0, equals));
    const std::string value = trimmed(line.substr(equals + 1));
    if (key == "ObjectType") {
      header = Header{};
      header.type = value;
    } else if (key == "ID") {
      header.id = static_cast<int>(numbers(value, lineNumber, "ID").at(0));
    } else if (key == "ParentID") {
      header.parentId = static_cast<int>(numbers(value, lineNumber, "ParentID").at(0));
    } else if (key == "TransformMatrix") {
      const std::vector<double> m = numbers(value, lineNumber, "TransformMatrix");
      if (m.size() != 9)
        throw std::invalid_argument("line " + std::to_string(lineNumber) +
                                    ": TransformMatrix needs 9 numbers");
      // ITK writes it row by row.
      header.matrix = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
    } else if (key == "Offset" || key == "Position") {
      const std::vector<double> o = numbers(value, lineNumber, key.c_str());
      if (o.size() != 3)
        throw std::invalid_argument("line " + std::to_string(lineNumber) + ": " + key +
                                    " needs 3 numbers");
      header.offset = Eigen::Vector3d(o.data());
    } else if (key == "ElementSpacing") {
      const std::vector<double> s = numbers(value, lineNumber, "ElementSpacing");
      if (s.size() != 3 || !(s[0] > 0 && s[1] > 0 && s[2] > 0))
        throw std::invalid_argument("line " + std::to_string(lineNumber) +
                                    ": ElementSpacing needs 3 positive numbers");
      header.spacing = Eigen::Vector3d(s.data());
    } else if (key == "PointDim") {
      header.columns = words(value);
    } else if (key == "NPoints") {
      header.points = static_cast<long>(numbers(value, lineNumber, "NPoints").at(0));
      if (header.points < 0)
        throw std::invalid_argument("line " + std::to_string(lineNumber) + ": NPoints is negative");
    } else if (key == "Points" && header.type == "Tube") {
      const auto column = [&](const char* name) {
        const auto at = std::find(header.columns.begin(), header.columns.end(), name);
        if (at == header.columns.end())
          throw std::invalid_argument("line " + std::to_string(lineNumber) + ": PointDim has no '" +
                                      name + "' column");
        return static_cast<std::size_t>(at - header.columns.begin());
      };
      const std::size_t x = column("x"), y = column("y"), z = column("z"), r = column("r");
      const std::size_t needed = std::max({ x, y, z, r }) + 1;
      TubeTreeTube tube;
      tube.id = header.id;
      tube.parentId = header.parentId;
      const double radiusScale = header.spacing.mean();
      for (long k = 0; k < header.points; ++k) {
        ++n;
        if (n >= lines.size())
          throw std::invalid_argument("tube " + std::to_string(header.id) + ": " +
                                      std::to_string(header.points) + " points were announced, " +
                                      std::to_string(k) + " follow");
        const int row = static_cast<int>(n) + 1;
        const std::vector<double> v = numbers(lines[n], row, "a point value");
        if (v.size() < needed)
          throw std::invalid_argument("line " + std::to_string(row) + ": " +
                                      std::to_string(v.size()) + " values, the point needs " +
                                      std::to_string(needed));
        const Eigen::Vector3d local(v[x], v[y], v[z]);
        tube.points.push_back(header.matrix * local.cwiseProduct(header.spacing) + header.offset);
        tube.radii.push_back(v[r] * radiusScale);
        if (!(tube.radii.back() > 0.0))
          throw std::invalid_argument("line " + std::to_string(row) + ": the radius " +
                                      std::to_string(v[r]) + " is not positive");
      }
      if (tube.points.size() >= 2)
        tubes.push_back(std::move(tube));
    }
  }
  if (tubes.empty())
    throw std::invalid_argument("no tube of two points or more: not a TubeTK vessel tree");
  return tubes;
}

} // namespace mrnav
