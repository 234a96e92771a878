#include "ZeroDOutlets.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace vesselmorph::zerod
{
namespace
{
/** The non-blank, non-comment lines of a file with their line numbers. */
std::vector<std::pair<int, std::string>> contentLines(std::istream& in)
{
  std::vector<std::pair<int, std::string>> lines;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
  {
    const auto first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#')
    {
      lines.push_back({ number, line.substr(first, line.find_last_not_of(" \t\r") - first + 1) });
    }
  }
  return lines;
}

std::vector<std::string> words(const std::string& line)
{
  std::istringstream in(line);
  std::vector<std::string> result;
  for (std::string w; in >> w;)
  {
    result.push_back(w);
  }
  return result;
}

/** The finite number a whole word spells; throws naming `what` and `where`. */
double number(const std::string& word, const std::string& what, const std::string& where)
{
  std::istringstream in(word);
  double v = 0.0;
  std::string rest;
  if (!(in >> v) || (in >> rest) || !std::isfinite(v))
  {
    throw InputError(where + ": " + what + " \"" + word + "\" is not a number");
  }
  return v;
}

double nonNegative(const std::string& word, const std::string& what, const std::string& where)
{
  const double v = number(word, what, where);
  if (v < 0.0)
  {
    throw InputError(where + ": " + what + " " + word + " is negative");
  }
  return v;
}

void checkNewFace(std::set<std::string>& faces, const std::string& face, const std::string& where)
{
  if (!faces.insert(face).second)
  {
    throw InputError(where + ": face \"" + face + "\" has a second entry");
  }
}
}

std::vector<BoundaryCondition> readRcrtFile(std::istream& in)
{
  const auto lines = contentLines(in);
  auto where = [&](size_t k) {
    return "rcrt.dat line " + std::to_string(k < lines.size() ? lines[k].first : lines.empty() ? 1 : lines.back().first + 1);
  };
  auto count = [&](size_t k, const char* what) {
    if (k >= lines.size())
    {
      throw InputError(where(k) + ": the file ends where " + std::string(what) + " is expected");
    }
    const double v = number(lines[k].second, what, where(k));
    if (!(v >= 1.0 && v <= 1e6 && v == std::floor(v)))
    {
      throw InputError(where(k) + ": " + std::string(what) + " " + lines[k].second + " is not a positive integer");
    }
    return static_cast<int>(v);
  };
  const int largest = count(0, "the number of distal-pressure rows");
  std::vector<BoundaryCondition> outlets;
  std::set<std::string> faces;
  size_t k = 1;
  while (k < lines.size())
  {
    const int rows = count(k, "an outlet's number of distal-pressure rows");
    if (rows > largest)
    {
      throw InputError(where(k) + ": " + std::to_string(rows) + " distal-pressure rows, more than the " +
        std::to_string(largest) + " of the first line");
    }
    if (k + 5 + rows > lines.size())
    {
      throw InputError(where(lines.size()) + ": the file ends inside an outlet (face name, Rp, C, Rd and " +
        std::to_string(rows) + " rows \"t Pd\" expected after " + where(k) + ")");
    }
    const std::string face = lines[k + 1].second;
    if (words(face).size() != 1)
    {
      throw InputError(where(k + 1) + ": expected a face name (one word): \"" + face + "\"");
    }
    checkNewFace(faces, face, where(k + 1));
    const double Rp = nonNegative(lines[k + 2].second, "Rp of " + face, where(k + 2));
    const double C = nonNegative(lines[k + 3].second, "C of " + face, where(k + 3));
    const double Rd = nonNegative(lines[k + 4].second, "Rd of " + face, where(k + 4));
    std::vector<double> times, pressures;
    for (size_t r = k + 5; r < k + 5 + rows; ++r)
    {
      const auto row = words(lines[r].second);
      if (row.size() != 2)
      {
        throw InputError(where(r) + ": expected a row \"t Pd\" of " + face + ": \"" + lines[r].second + "\"");
      }
      const double t = nonNegative(row[0], "time", where(r));
      if (!times.empty() && !(t > times.back()))
      {
        throw InputError(where(r) + ": time " + row[0] + " of " + face + " does not increase");
      }
      times.push_back(t);
      pressures.push_back(number(row[1], "Pd", where(r)));
    }
    auto bc = BoundaryCondition::rcr(face, Rp, C, Rd, pressures.front());
    if (std::any_of(pressures.begin(), pressures.end(), [&](double p) { return p != pressures.front(); }))
    {
      bc.parameters["Pd"] = ParameterValue(times, pressures);
    }
    outlets.push_back(bc);
    k += 5 + rows;
  }
  if (outlets.empty())
  {
    throw InputError("rcrt.dat has no outlet");
  }
  return outlets;
}

std::vector<BoundaryCondition> readResistanceFile(std::istream& in)
{
  std::vector<BoundaryCondition> outlets;
  std::set<std::string> faces;
  for (const auto& [line, text] : contentLines(in))
  {
    const std::string where = "resistance.dat line " + std::to_string(line);
    const auto fields = words(text);
    if (fields.size() < 2 || fields.size() > 3)
    {
      throw InputError(where + ": expected \"face R\" or \"face R Pd\": \"" + text + "\"");
    }
    checkNewFace(faces, fields[0], where);
    const double R = nonNegative(fields[1], "R of " + fields[0], where);
    const double Pd = fields.size() == 3 ? number(fields[2], "Pd of " + fields[0], where) : 0.0;
    outlets.push_back(BoundaryCondition::resistance(fields[0], R, Pd));
  }
  if (outlets.empty())
  {
    throw InputError("resistance.dat has no outlet");
  }
  return outlets;
}

std::map<int, BoundaryCondition> outletConditionsByEnd(const VesselTree& tree,
  const std::map<int, std::string>& endNames, const std::vector<BoundaryCondition>& conditions, bool everyOutlet)
{
  std::map<std::string, int> endByName;
  for (const auto& [node, name] : endNames)
  {
    endByName[name] = node;
  }
  std::map<int, BoundaryCondition> byEnd;
  for (const auto& bc : conditions)
  {
    const auto end = endByName.find(bc.name);
    if (end == endByName.end())
    {
      throw InputError("the outlet \"" + bc.name + "\" of the boundary conditions is not a cap face at an end of the centerlines");
    }
    if (end->second == tree.inletNode())
    {
      throw InputError("\"" + bc.name + "\" has an outlet boundary condition but is the centerlines' inlet");
    }
    if (!byEnd.emplace(end->second, bc).second)
    {
      throw InputError("the outlet \"" + bc.name + "\" has more than one boundary condition");
    }
  }
  for (size_t n = 0; everyOutlet && n < tree.nodes().size(); ++n)
  {
    const int node = static_cast<int>(n);
    if (!tree.nodes()[n].isEnd() || node == tree.inletNode() || byEnd.count(node))
    {
      continue;
    }
    const auto name = endNames.find(node);
    std::ostringstream where;
    where << "(" << tree.nodes()[n].position.x() << ", " << tree.nodes()[n].position.y() << ", "
          << tree.nodes()[n].position.z() << ")";
    throw InputError(name == endNames.end()
        ? "the outlet at " + where.str() + " is closed by no named cap face, so it has no boundary condition"
        : "the outlet \"" + name->second + "\" has no boundary condition (no entry in the boundary-condition files)");
  }
  return byEnd;
}
}
