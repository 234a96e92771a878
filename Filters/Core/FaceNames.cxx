#include "FaceNames.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <climits>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>

namespace vesselmorph
{
namespace
{
const char* const Space = " \t\r\n";

std::string trim(const std::string& s)
{
  const auto first = s.find_first_not_of(Space);
  return first == std::string::npos ? std::string() : s.substr(first, s.find_last_not_of(Space) - first + 1);
}

/** The integer a whole string spells, or nothing. */
bool parseInteger(const std::string& s, int& value)
{
  if (s.empty() || s.find_first_of(Space) != std::string::npos)
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE || v < INT_MIN || v > INT_MAX)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

/** Adds a face after the checks both file kinds share; `where` names the file and line. */
void addFace(FaceNames& faces, std::map<std::string, int>& idOfName, int id, const FaceName& face,
  const std::string& where)
{
  if (face.name.empty())
  {
    throw InputError(where + ": face " + std::to_string(id) + " has an empty name");
  }
  if (face.name.find_first_of(Space) != std::string::npos)
  {
    throw InputError(where + ": face name \"" + face.name +
      "\" contains white space (boundary-condition files name faces by single words)");
  }
  if (faces.count(id))
  {
    throw InputError(where + ": face id " + std::to_string(id) + " is named twice (\"" + faces[id].name + "\" and \"" +
      face.name + "\")");
  }
  const auto named = idOfName.emplace(face.name, id);
  if (!named.second)
  {
    throw InputError(where + ": faces " + std::to_string(named.first->second) + " and " + std::to_string(id) +
      " have the same name \"" + face.name + "\"");
  }
  faces[id] = face;
}

/** XML character references: the five named entities and ASCII numeric ones. */
std::string decodeEntities(const std::string& value, const std::string& where)
{
  std::string out;
  for (size_t i = 0; i < value.size(); ++i)
  {
    if (value[i] != '&')
    {
      out += value[i];
      continue;
    }
    const auto end = value.find(';', i);
    const std::string entity = end == std::string::npos ? value.substr(i) : value.substr(i + 1, end - i - 1);
    static const std::map<std::string, char> named = { { "amp", '&' }, { "lt", '<' }, { "gt", '>' },
      { "quot", '"' }, { "apos", '\'' } };
    int code = -1;
    if (end != std::string::npos && named.count(entity))
    {
      code = named.at(entity);
    }
    else if (end != std::string::npos && entity.size() > 1 && entity[0] == '#')
    {
      const bool hex = entity[1] == 'x';
      const std::string digits = entity.substr(hex ? 2 : 1);
      char* stop = nullptr;
      const long v = digits.empty() ? -1 : std::strtol(digits.c_str(), &stop, hex ? 16 : 10);
      code = !digits.empty() && *stop == '\0' && v > 0 && v < 128 ? static_cast<int>(v) : -1;
    }
    if (code < 0)
    {
      throw InputError(where + ": unknown character reference \"&" + entity + "\"");
    }
    out += static_cast<char>(code);
    i = end;
  }
  return out;
}

double triangleArea(const SurfaceMesh& mesh, int t)
{
  const auto& tri = mesh.triangles[t];
  return 0.5 * (mesh.points[tri[1]] - mesh.points[tri[0]]).cross(mesh.points[tri[2]] - mesh.points[tri[0]]).norm();
}

std::string format(double value)
{
  std::ostringstream s;
  s.precision(4);
  s << value;
  return s.str();
}

std::string format(const Vec3& p)
{
  // Round-off next to the other coordinates prints as 0.
  auto tidy = [&](double v) { return format(std::abs(v) < 1e-9 * p.norm() ? 0.0 : v); };
  return "(" + tidy(p.x()) + ", " + tidy(p.y()) + ", " + tidy(p.z()) + ")";
}
}

FaceNames readModelFaceNames(std::istream& in)
{
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Line numbers counted on from the previous tag (tags come in increasing order).
  size_t counted = 0;
  long line = 1;
  auto where = [&](size_t offset) {
    line += std::count(text.begin() + counted, text.begin() + offset, '\n');
    counted = offset;
    return "model file line " + std::to_string(line);
  };
  FaceNames faces;
  std::map<std::string, int> idOfName;
  for (size_t pos = text.find('<'); pos != std::string::npos; pos = text.find('<', pos + 1))
  {
    if (text.compare(pos, 4, "<!--") == 0)
    {
      const auto end = text.find("-->", pos + 4);
      if (end == std::string::npos)
      {
        throw InputError(where(pos) + ": unterminated comment");
      }
      pos = end + 2;
      continue;
    }
    const auto nameEnd = std::min(text.find_first_of(" \t\r\n/>", pos + 1), text.size());
    if (text.compare(pos + 1, nameEnd - pos - 1, "face") != 0)
    {
      continue;
    }
    // Attributes up to the end of the tag: name = "value" or name = 'value'.
    const std::string at = where(pos);
    std::map<std::string, std::string> attributes;
    size_t i = nameEnd;
    while (true)
    {
      i = text.find_first_not_of(Space, i);
      if (i == std::string::npos)
      {
        throw InputError(at + ": unterminated <face> tag");
      }
      if (text[i] == '>' || text.compare(i, 2, "/>") == 0)
      {
        break;
      }
      const auto keyEnd = text.find_first_of(" \t\r\n=/>", i);
      const std::string key = text.substr(i, keyEnd - i);
      const auto equals = keyEnd == std::string::npos ? keyEnd : text.find_first_not_of(Space, keyEnd);
      const auto quote = equals == std::string::npos || text[equals] != '=' ? std::string::npos
                                                                           : text.find_first_not_of(Space, equals + 1);
      if (quote == std::string::npos || (text[quote] != '"' && text[quote] != '\''))
      {
        throw InputError(at + ": attribute \"" + key + "\" of <face> needs a quoted value");
      }
      const auto close = text.find(text[quote], quote + 1);
      if (close == std::string::npos)
      {
        throw InputError(at + ": unterminated value of attribute \"" + key + "\"");
      }
      attributes[key] = decodeEntities(text.substr(quote + 1, close - quote - 1), at);
      i = close + 1;
    }
    int id = 0;
    if (!attributes.count("id") || !parseInteger(trim(attributes["id"]), id))
    {
      throw InputError(at + ": <face> needs an integer id (found \"" + attributes["id"] + "\")");
    }
    if (!attributes.count("name"))
    {
      throw InputError(at + ": <face id=\"" + std::to_string(id) + "\"> has no name");
    }
    FaceName face{ attributes["name"], FaceType::Unknown };
    const std::string type = attributes["type"];
    if (type == "wall" || type == "cap")
    {
      face.type = type == "wall" ? FaceType::Wall : FaceType::Cap;
    }
    else if (!type.empty())
    {
      throw InputError(at + ": face \"" + face.name + "\" has type \"" + type + "\" (wall or cap expected)");
    }
    addFace(faces, idOfName, id, face, at);
    pos = i;
  }
  if (faces.empty())
  {
    throw InputError("the model file names no faces (<face id= name= type=> elements)");
  }
  return faces;
}

FaceNames readFaceNamesFile(std::istream& in)
{
  FaceNames faces;
  std::map<std::string, int> idOfName;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
  {
    const std::string where = "face names file line " + std::to_string(number);
    const std::string content = trim(line);
    std::istringstream words(content);
    std::string command, variable;
    words >> command >> variable;
    if (content.empty() || content[0] == '#' || command == "global")
    {
      continue;
    }
    const auto open = variable.find('(');
    const std::string array = variable.substr(0, open);
    if (command == "set" && array != "gPolyDataFaceNames" && array != "gOCCTFaceNames")
    {
      continue; // gPolyDataFaceNamesInfo and the like
    }
    int id = 0;
    if (command != "set" || open == std::string::npos || variable.back() != ')' ||
      !parseInteger(variable.substr(open + 1, variable.size() - open - 2), id))
    {
      throw InputError(where + ": expected \"set gPolyDataFaceNames(<id>) {<name>}\": \"" + content + "\"");
    }
    std::string name;
    std::getline(words, name);
    name = trim(name);
    if (name.size() >= 2 && ((name.front() == '{' && name.back() == '}') || (name.front() == '"' && name.back() == '"')))
    {
      name = trim(name.substr(1, name.size() - 2));
    }
    FaceName face{ name, FaceType::Unknown };
    if (name.compare(0, 4, "wall") == 0)
    {
      face.type = FaceType::Wall;
    }
    else if (name.compare(0, 3, "cap") == 0)
    {
      face.type = FaceType::Cap;
    }
    addFace(faces, idOfName, id, face, where);
  }
  if (faces.empty())
  {
    throw InputError("the face names file names no faces (set gPolyDataFaceNames(<id>) {<name>} lines)");
  }
  return faces;
}

FaceNames readFaceNames(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
  {
    throw InputError("cannot open the face names file " + path);
  }
  const bool model = path.size() >= 4 && path.compare(path.size() - 4, 4, ".mdl") == 0;
  try
  {
    return model ? readModelFaceNames(file) : readFaceNamesFile(file);
  }
  catch (const InputError& e)
  {
    throw InputError(path + ": " + e.what());
  }
}

std::map<int, EndFace> matchCapsToEnds(const VesselTree& tree, const SurfaceMesh& mesh, const FaceNames& names)
{
  if (mesh.faceIds.empty())
  {
    throw InputError("the surface has no ModelFaceID (or CellEntityIds) cell array: its cap faces cannot be named");
  }
  std::map<int, std::vector<int>> faceTriangles;
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    faceTriangles[mesh.faceIds[t]].push_back(static_cast<int>(t));
  }
  // Faces of unknown type are caps when they are planar faces at an end.
  std::set<int> planarAtEnd;
  if (std::any_of(names.begin(), names.end(), [](const auto& f) { return f.second.type == FaceType::Unknown; }))
  {
    for (const auto& cap : detectCaps(tree, mesh))
    {
      planarAtEnd.insert(cap.faceId);
    }
  }
  std::map<int, EndFace> matched;
  for (const auto& [id, face] : names)
  {
    if (face.type == FaceType::Wall || (face.type == FaceType::Unknown && !planarAtEnd.count(id)))
    {
      continue;
    }
    const auto triangles = faceTriangles.find(id);
    if (triangles == faceTriangles.end())
    {
      throw InputError("cap face \"" + face.name + "\" (ModelFaceID " + std::to_string(id) +
        ") has no triangle on the surface: the face names belong to another model");
    }
    Vec3 centroid = Vec3::Zero();
    double area = 0.0;
    for (int t : triangles->second)
    {
      const auto& tri = mesh.triangles[t];
      const double a = triangleArea(mesh, t);
      centroid += a * (mesh.points[tri[0]] + mesh.points[tri[1]] + mesh.points[tri[2]]) / 3.0;
      area += a;
    }
    if (!(area > 0.0))
    {
      throw InputError("cap face \"" + face.name + "\" (ModelFaceID " + std::to_string(id) + ") has no area");
    }
    centroid /= area;
    double radius = 0.0; // of the cap's rim
    for (int t : triangles->second)
    {
      for (auto p : mesh.triangles[t])
      {
        radius = std::max(radius, (mesh.points[p] - centroid).norm());
      }
    }
    int nearest = -1;
    double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
    for (size_t n = 0; n < tree.nodes().size(); ++n)
    {
      if (!tree.nodes()[n].isEnd())
      {
        continue;
      }
      const double d = (tree.nodes()[n].position - centroid).norm();
      if (d < d1)
      {
        d2 = d1;
        d1 = d;
        nearest = static_cast<int>(n);
      }
      else if (d < d2)
      {
        d2 = d;
      }
    }
    const std::string label = "cap face \"" + face.name + "\" (ModelFaceID " + std::to_string(id) + ", centre " +
      format(centroid) + ", radius " + format(radius) + ")";
    if (nearest < 0 || !(d1 <= 2.0 * radius))
    {
      throw InputError(label + " is " + format(d1) + " from the nearest centerline end: the centerlines do not reach it");
    }
    if (d2 <= 2.0 * radius && d2 - d1 < 0.5 * radius)
    {
      throw InputError(label + " is about as near to two centerline ends (" + format(d1) + " and " + format(d2) +
        "): which one it closes is ambiguous");
    }
    if (matched.count(nearest))
    {
      throw InputError("cap faces \"" + matched[nearest].name + "\" and \"" + face.name +
        "\" are both nearest to the centerline end at " + format(tree.nodes()[nearest].position));
    }
    matched[nearest] = { id, face.name, centroid };
  }
  return matched;
}
}
