// SimVascular face names and outlet files: parsers (exact messages), the geometric matching of
// cap faces to centerline ends, and models built with the files' and coronary outlets.
#include "FaceNames.h"
#include "ZeroDJson.h"
#include "ZeroDModelBuilder.h"
#include "ZeroDOutlets.h"
#include "ZeroDSolver.h"

#include "IdealizedVessel.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

using namespace vesselmorph;
using namespace vesselmorph::zerod;

namespace
{
constexpr double Pi = 3.14159265358979323846;

/** The InputError message `read` raises (empty if none). */
template <typename Read>
std::string errorOf(Read read)
{
  try
  {
    read();
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}

FaceNames mdl(const std::string& text)
{
  std::istringstream in(text);
  return readModelFaceNames(in);
}

FaceNames facenames(const std::string& text)
{
  std::istringstream in(text);
  return readFaceNamesFile(in);
}

std::vector<BoundaryCondition> rcrt(const std::string& text)
{
  std::istringstream in(text);
  return readRcrtFile(in);
}

std::vector<BoundaryCondition> resistances(const std::string& text)
{
  std::istringstream in(text);
  return readResistanceFile(in);
}

double value(const BoundaryCondition& bc, const std::string& key)
{
  return bc.parameters.at(key).values.at(0);
}

/** A symmetric Y: trunk along z from the origin, two daughters. */
VesselTree bifurcation(const TreeOptions& options = {})
{
  VesselParameters p;
  p.shape = VesselShape::Bifurcation;
  p.radius = 0.5;
  p.length = 5.0;
  p.daughterLength = 4.0;
  const auto c = idealizedCenterline(p);
  CenterlineInput input{ c.points, {}, c.radius };
  for (const auto& line : c.lines)
  {
    input.lines.push_back({ line[0], line[1] });
  }
  return VesselTree::fromCenterlines(input, options);
}

/** Adds a flat disc (a fan of triangles) of face `id` at `center`, facing `normal`. */
void addDisc(SurfaceMesh& mesh, int id, const Vec3& center, const Vec3& normal, double radius)
{
  const Vec3 u = normal.unitOrthogonal(), v = normal.normalized().cross(u);
  const auto c = static_cast<std::uint32_t>(mesh.points.size());
  mesh.points.push_back(center);
  const int n = 16;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2.0 * Pi * k / n;
    mesh.points.push_back(center + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  for (int k = 0; k < n; ++k)
  {
    mesh.triangles.push_back({ c, c + 1 + k, c + 1 + (k + 1) % n });
    mesh.faceIds.push_back(id);
  }
}

/** The tree's ends: inlet first, then the outlets by increasing x. */
std::vector<int> ends(const VesselTree& tree)
{
  std::vector<int> result{ tree.inletNode() };
  for (size_t n = 0; n < tree.nodes().size(); ++n)
  {
    if (tree.nodes()[n].isEnd() && static_cast<int>(n) != tree.inletNode())
    {
      result.push_back(static_cast<int>(n));
    }
  }
  std::sort(result.begin() + 1, result.end(),
    [&](int a, int b) { return tree.nodes()[a].position.x() < tree.nodes()[b].position.x(); });
  return result;
}

/** Cap discs at the Y's ends: inlet face 5, outlets 3 (lower x) and 4; a wall triangle of face 1. */
SurfaceMesh capDiscs(const VesselTree& tree)
{
  SurfaceMesh mesh;
  const auto e = ends(tree);
  const int ids[] = { 5, 3, 4 };
  for (int k = 0; k < 3; ++k)
  {
    const auto& node = tree.nodes()[e[k]];
    const int b = node.branches.front();
    const double s = tree.branches()[b].startNode == e[k] ? 0.0 : tree.branches()[b].length();
    addDisc(mesh, ids[k], node.position, tree.tangent(b, s), tree.radius(b, s));
  }
  mesh.points.push_back(Vec3(2, 0, 2));
  mesh.points.push_back(Vec3(2, 0.1, 2));
  mesh.points.push_back(Vec3(2, 0, 2.1));
  const auto w = static_cast<std::uint32_t>(mesh.points.size());
  mesh.triangles.push_back({ w - 3, w - 2, w - 1 });
  mesh.faceIds.push_back(1);
  return mesh;
}

const char* const DemoMdl = R"(<?xml version="1.0" encoding="UTF-8" ?>
<format version="1.0" />
<model type="PolyData">
  <faces>
    <!-- <face id="9" name="commented_out" type="cap" /> -->
    <face id="1" name="wall_y" type="wall" visible="true" />
    <face id="5" name="cap_in" type="cap" />
    <face id='4' name="cap_right&amp;up" type="cap"/>
    <face id="3" type="cap" name="cap_left" opacity="1" />
  </faces>
</model>
)";

std::map<int, std::string> nameOfEnd(const std::map<int, EndFace>& matched)
{
  std::map<int, std::string> names;
  for (const auto& [node, face] : matched)
  {
    names[node] = face.name;
  }
  return names;
}

/**
 * The steady flows of a built Y's two daughters (by branch), and the split the daughters' vessels
 * and outlet resistances predict: equal junction pressure Q (sum(R + S Q) + R_outlet) on both
 * sides, solved by bisection.
 */
void checkSteadySplit(const BuiltModel& built, int left, int right,
  const std::map<int, double>& outletResistance, double inflow)
{
  const Result result = solve(built.model);
  const int last = static_cast<int>(result.times.size()) - 1;
  std::map<int, double> R, S, flow;
  for (size_t k = 0; k < built.segments.size(); ++k)
  {
    const int branch = built.segments[k].branch;
    R[branch] += built.model.vessels[k].parameters.at("R_poiseuille").values.at(0);
    S[branch] += built.model.vessels[k].parameters.at("stenosis_coefficient").values.at(0);
    if (!built.model.vessels[k].outletBoundary.empty())
    {
      flow[branch] = result.y(result.findVessel(built.segments[k].name)->flowOut, last);
    }
  }
  auto drop = [&](int b, double q) { return q * (R[b] + S[b] * q + outletResistance.at(b)); };
  double low = 0.0, high = inflow;
  for (int i = 0; i < 200; ++i)
  {
    const double q = 0.5 * (low + high);
    (drop(left, q) > drop(right, inflow - q) ? high : low) = q;
  }
  EXPECT_NEAR(flow[left], low, 1e-6 * inflow);
  EXPECT_NEAR(flow[left] + flow[right], inflow, 1e-9);
  // The outlet values matter: the split is far from even.
  EXPECT_GT(std::abs(flow[left] - 0.5 * inflow), 0.1 * inflow);
}

std::filesystem::path sharedModel(const char* relative)
{
  const char* fromEnvironment = std::getenv("VESSELMORPH_SHARED_DATA");
  const std::filesystem::path root =
    fromEnvironment && *fromEnvironment ? fromEnvironment : VESSELMORPH_SHARED_DATA;
  return root / "models" / relative;
}
}

TEST(FaceNames, ModelFile)
{
  const auto faces = mdl(DemoMdl);
  ASSERT_EQ(faces.size(), 4u);
  EXPECT_EQ(faces.at(1).name, "wall_y");
  EXPECT_EQ(faces.at(1).type, FaceType::Wall);
  EXPECT_EQ(faces.at(4).name, "cap_right&up");
  EXPECT_EQ(faces.at(3).name, "cap_left");
  EXPECT_EQ(faces.at(3).type, FaceType::Cap);
  EXPECT_EQ(faces.count(9), 0u);
}

TEST(FaceNames, ModelFileErrors)
{
  EXPECT_EQ(errorOf([] { mdl("<faces>\n<face name=\"a\" type=\"cap\"/>"); }),
    "model file line 2: <face> needs an integer id (found \"\")");
  EXPECT_EQ(errorOf([] { mdl("<face id=\"2x\" name=\"a\"/>"); }),
    "model file line 1: <face> needs an integer id (found \"2x\")");
  EXPECT_EQ(errorOf([] { mdl("<face id=\"2\" type=\"cap\"/>"); }), "model file line 1: <face id=\"2\"> has no name");
  EXPECT_EQ(errorOf([] { mdl("<face id=\"2\" name=\"a\" type=\"inlet\"/>"); }),
    "model file line 1: face \"a\" has type \"inlet\" (wall or cap expected)");
  EXPECT_EQ(errorOf([] { mdl("<face id=\"2\" name=\"a\"/>\n<face id=\"2\" name=\"b\"/>"); }),
    "model file line 2: face id 2 is named twice (\"a\" and \"b\")");
  EXPECT_EQ(errorOf([] { mdl("<face id=\"2\" name=\"a\"/><face id=\"3\" name=\"a\"/>"); }),
    "model file line 1: faces 2 and 3 have the same name \"a\"");
  EXPECT_EQ(errorOf([] { mdl("<face id=\"2\" name=\"a b\"/>"); }),
    "model file line 1: face name \"a b\" contains white space (boundary-condition files name faces by single words)");
  EXPECT_EQ(errorOf([] { mdl("\n<face id=\"2\" name=\"a"); }), "model file line 2: unterminated value of attribute \"name\"");
  EXPECT_EQ(errorOf([] { mdl("<face id=\"2\" name=a/>"); }),
    "model file line 1: attribute \"name\" of <face> needs a quoted value");
  EXPECT_EQ(errorOf([] { mdl("<face id=\"2\" name=\"a\""); }), "model file line 1: unterminated <face> tag");
  EXPECT_EQ(errorOf([] { mdl("<face id=\"2\" name=\"&bogus;\"/>"); }),
    "model file line 1: unknown character reference \"&bogus\"");
  EXPECT_EQ(errorOf([] { mdl("<faces></faces>"); }), "the model file names no faces (<face id= name= type=> elements)");
  EXPECT_EQ(errorOf([] { mdl("<!-- <face id=\"2\" name=\"a\"/>"); }), "model file line 1: unterminated comment");
}

TEST(FaceNames, FaceNamesFile)
{
  const auto faces = facenames("global gPolyDataFaceNames\nglobal gPolyDataFaceNamesInfo\n"
                               "set gPolyDataFaceNamesInfo(timestamp) {1500000000}\n"
                               "set gPolyDataFaceNamesInfo(model_file_name) {demo.vtp}\n\n"
                               "set gPolyDataFaceNames(1) {wall_aorta}\n"
                               "set gPolyDataFaceNames(3) {cap_aorta}\n"
                               "  set gPolyDataFaceNames(7) {outflow}  \n");
  ASSERT_EQ(faces.size(), 3u);
  EXPECT_EQ(faces.at(1).type, FaceType::Wall);
  EXPECT_EQ(faces.at(3).name, "cap_aorta");
  EXPECT_EQ(faces.at(3).type, FaceType::Cap);
  EXPECT_EQ(faces.at(7).name, "outflow");
  EXPECT_EQ(faces.at(7).type, FaceType::Unknown);
  EXPECT_EQ(errorOf([] { facenames("set gPolyDataFaceNames(x) {a}\n"); }),
    "face names file line 1: expected \"set gPolyDataFaceNames(<id>) {<name>}\": \"set gPolyDataFaceNames(x) {a}\"");
  EXPECT_EQ(errorOf([] { facenames("global gPolyDataFaceNames\nputs hello\n"); }),
    "face names file line 2: expected \"set gPolyDataFaceNames(<id>) {<name>}\": \"puts hello\"");
  EXPECT_EQ(errorOf([] { facenames("set gPolyDataFaceNames(2) {}\n"); }),
    "face names file line 1: face 2 has an empty name");
  EXPECT_EQ(errorOf([] { facenames("set gOCCTFaceNames(2) {a}\nset gOCCTFaceNames(2) {b}\n"); }),
    "face names file line 2: face id 2 is named twice (\"a\" and \"b\")");
  EXPECT_EQ(errorOf([] { facenames("global gPolyDataFaceNames\n"); }),
    "the face names file names no faces (set gPolyDataFaceNames(<id>) {<name>} lines)");
}

TEST(FaceNames, SimVascularModels)
{
  const auto demo = sharedModel("sv_demo_aortoiliac/demo.mdl");
  if (!std::filesystem::exists(demo))
  {
    GTEST_SKIP() << "shared data not found: " << demo;
  }
  const auto faces = readFaceNames(demo.string());
  ASSERT_EQ(faces.size(), 5u);
  EXPECT_EQ(faces.at(2).name, "wall_right_iliac");
  EXPECT_EQ(faces.at(5).name, "cap_aorta_2");
  EXPECT_EQ(faces.at(5).type, FaceType::Cap);
  const auto cylinder = readFaceNames(sharedModel("sv_cylinder/cylinder-model.mdl").string());
  ASSERT_EQ(cylinder.size(), 3u);
  EXPECT_EQ(cylinder.at(3).name, "inflow");
  EXPECT_EQ(cylinder.at(3).type, FaceType::Cap);
  EXPECT_EQ(cylinder.at(1).type, FaceType::Wall);
  EXPECT_EQ(errorOf([] { readFaceNames("/nonexistent/model.mdl"); }),
    "cannot open the face names file /nonexistent/model.mdl");
}

TEST(FaceNames, CapsMatchTheNearestEnds)
{
  const auto tree = bifurcation();
  const auto mesh = capDiscs(tree);
  const auto e = ends(tree);
  const auto matched = matchCapsToEnds(tree, mesh, mdl(DemoMdl));
  ASSERT_EQ(matched.size(), 3u);
  EXPECT_EQ(matched.at(e[0]).name, "cap_in");
  EXPECT_EQ(matched.at(e[1]).name, "cap_left");
  EXPECT_EQ(matched.at(e[2]).name, "cap_right&up");
  EXPECT_EQ(matched.at(e[2]).faceId, 4);
  EXPECT_NEAR((matched.at(e[1]).centroid - tree.nodes()[e[1]].position).norm(), 0.0, 1e-9);
  // Faces named without a type (a .facenames file) are caps when they are planar at an end.
  const auto unknown = matchCapsToEnds(tree, mesh,
    facenames("set gPolyDataFaceNames(1) {side}\nset gPolyDataFaceNames(3) {left}\nset gPolyDataFaceNames(4) {right}\n"));
  ASSERT_EQ(unknown.size(), 2u);
  EXPECT_EQ(unknown.at(e[1]).name, "left");
  EXPECT_EQ(unknown.at(e[2]).name, "right");
}

TEST(FaceNames, TreeRootedAtAChosenEnd)
{
  // The inlet can be any end, e.g. the cap that the outlet files leave without a condition.
  const auto tree = bifurcation();
  const Vec3 outlet = tree.nodes()[ends(tree)[2]].position;
  TreeOptions options;
  options.inlet = outlet + Vec3(0.01, 0, 0);
  const auto rooted = bifurcation(options);
  EXPECT_NEAR((rooted.nodes()[rooted.inletNode()].position - outlet).norm(), 0.0, 1e-12);
  EXPECT_EQ(rooted.numberOfEnds(), 3);
}

TEST(FaceNames, MatchingErrors)
{
  const auto tree = bifurcation();
  const auto e = ends(tree);
  SurfaceMesh noIds = capDiscs(tree);
  noIds.faceIds.clear();
  EXPECT_EQ(errorOf([&] { matchCapsToEnds(tree, noIds, mdl(DemoMdl)); }),
    "the surface has no ModelFaceID (or CellEntityIds) cell array: its cap faces cannot be named");
  EXPECT_EQ(errorOf([&] { matchCapsToEnds(tree, capDiscs(tree), mdl("<face id=\"8\" name=\"cap_x\" type=\"cap\"/>")); }),
    "cap face \"cap_x\" (ModelFaceID 8) has no triangle on the surface: the face names belong to another model");
  // A cap far from every end: the centerlines do not reach it.
  SurfaceMesh far = capDiscs(tree);
  addDisc(far, 6, Vec3(0, 0, -3), Vec3::UnitZ(), 0.5);
  EXPECT_EQ(errorOf([&] { matchCapsToEnds(tree, far, mdl("<face id=\"6\" name=\"cap_far\" type=\"cap\"/>")); }),
    "cap face \"cap_far\" (ModelFaceID 6, centre (0, 0, -3), radius 0.5) is 3 from the nearest centerline end: the "
    "centerlines do not reach it");
  // Two caps at one end.
  SurfaceMesh twice = capDiscs(tree);
  addDisc(twice, 6, tree.nodes()[e[0]].position + Vec3(0, 0, -0.05), Vec3::UnitZ(), 0.5);
  EXPECT_EQ(errorOf([&] {
    matchCapsToEnds(tree, twice, mdl("<face id=\"5\" name=\"cap_in\" type=\"cap\"/><face id=\"6\" name=\"cap_also\" type=\"cap\"/>"));
  }),
    "cap faces \"cap_in\" and \"cap_also\" are both nearest to the centerline end at (0, 0, 0)");
  // A wide cap midway between the two outlets.
  SurfaceMesh between = capDiscs(tree);
  const Vec3 middle = 0.5 * (tree.nodes()[e[1]].position + tree.nodes()[e[2]].position);
  const double gap = (tree.nodes()[e[1]].position - tree.nodes()[e[2]].position).norm();
  addDisc(between, 6, middle, Vec3::UnitZ(), gap);
  const std::string ambiguous =
    errorOf([&] { matchCapsToEnds(tree, between, mdl("<face id=\"6\" name=\"cap_wide\" type=\"cap\"/>")); });
  EXPECT_NE(ambiguous.find("cap face \"cap_wide\" (ModelFaceID 6"), std::string::npos) << ambiguous;
  EXPECT_NE(ambiguous.find("is about as near to two centerline ends"), std::string::npos) << ambiguous;
  EXPECT_NE(ambiguous.find("which one it closes is ambiguous"), std::string::npos) << ambiguous;
}

TEST(OutletFiles, Rcrt)
{
  const auto outlets = rcrt("3\n2\ncap_a\n90.0\n0.0008\n1200\n0.0 0.0\n1.0 0.0\n"
                            "3\ncap_b\n12.5\n1.5e-4\n987\n0.0 10\n0.5 20\n1.0 10\n");
  ASSERT_EQ(outlets.size(), 2u);
  EXPECT_EQ(outlets[0].name, "cap_a");
  EXPECT_EQ(outlets[0].type, "RCR");
  EXPECT_DOUBLE_EQ(value(outlets[0], "Rp"), 90.0);
  EXPECT_DOUBLE_EQ(value(outlets[0], "C"), 0.0008);
  EXPECT_DOUBLE_EQ(value(outlets[0], "Rd"), 1200.0);
  EXPECT_FALSE(outlets[0].parameters.at("Pd").isTimeSeries());
  EXPECT_DOUBLE_EQ(value(outlets[0], "Pd"), 0.0);
  const auto& pd = outlets[1].parameters.at("Pd");
  ASSERT_TRUE(pd.isTimeSeries());
  EXPECT_EQ(pd.times, (std::vector<double>{ 0.0, 0.5, 1.0 }));
  EXPECT_EQ(pd.values, (std::vector<double>{ 10.0, 20.0, 10.0 }));
}

TEST(OutletFiles, RcrtErrors)
{
  const std::string outlet = "2\ncap_a\n90\n0.0008\n1200\n0 0\n1 0\n";
  EXPECT_EQ(errorOf([] { rcrt(""); }),
    "rcrt.dat line 1: the file ends where the number of distal-pressure rows is expected");
  EXPECT_EQ(errorOf([] { rcrt("two\n"); }), "rcrt.dat line 1: the number of distal-pressure rows \"two\" is not a number");
  EXPECT_EQ(errorOf([] { rcrt("2\n"); }), "rcrt.dat has no outlet");
  EXPECT_EQ(errorOf([] { rcrt("2\n0\ncap_a\n"); }),
    "rcrt.dat line 2: an outlet's number of distal-pressure rows 0 is not a positive integer");
  EXPECT_EQ(errorOf([] { rcrt("2\n3\ncap_a\n90\n0.0008\n1200\n0 0\n1 0\n2 0\n"); }),
    "rcrt.dat line 2: 3 distal-pressure rows, more than the 2 of the first line");
  EXPECT_EQ(errorOf([] { rcrt("2\n2\ncap_a\n90\n0.0008\n1200\n0 0\n"); }),
    "rcrt.dat line 8: the file ends inside an outlet (face name, Rp, C, Rd and 2 rows \"t Pd\" expected after "
    "rcrt.dat line 2)");
  EXPECT_EQ(errorOf([] { rcrt("2\n2\ncap_a\n9O\n0.0008\n1200\n0 0\n1 0\n"); }),
    "rcrt.dat line 4: Rp of cap_a \"9O\" is not a number");
  EXPECT_EQ(errorOf([] { rcrt("2\n2\ncap_a\n90\n-0.0008\n1200\n0 0\n1 0\n"); }),
    "rcrt.dat line 5: C of cap_a -0.0008 is negative");
  EXPECT_EQ(errorOf([] { rcrt("2\n2\ncap_a\n90\n0.0008\n1200\n0.5 0\n0.5 0\n"); }),
    "rcrt.dat line 8: time 0.5 of cap_a does not increase");
  EXPECT_EQ(errorOf([] { rcrt("2\n2\ncap_a\n90\n0.0008\n1200\n0 0\n1\n"); }),
    "rcrt.dat line 8: expected a row \"t Pd\" of cap_a: \"1\"");
  EXPECT_EQ(errorOf([] { rcrt("2\n2\ncap a\n90\n0.0008\n1200\n0 0\n1 0\n"); }),
    "rcrt.dat line 3: expected a face name (one word): \"cap a\"");
  EXPECT_EQ(errorOf([&] { rcrt("2\n" + outlet + outlet); }), "rcrt.dat line 10: face \"cap_a\" has a second entry");
}

TEST(OutletFiles, Resistance)
{
  const auto outlets = resistances("# face R\ncap_aorta_2 10.0\n\ncap_b 25 1333.2\n");
  ASSERT_EQ(outlets.size(), 2u);
  EXPECT_EQ(outlets[0].type, "RESISTANCE");
  EXPECT_EQ(outlets[0].name, "cap_aorta_2");
  EXPECT_DOUBLE_EQ(value(outlets[0], "R"), 10.0);
  EXPECT_DOUBLE_EQ(value(outlets[0], "Pd"), 0.0);
  EXPECT_DOUBLE_EQ(value(outlets[1], "Pd"), 1333.2);
  EXPECT_EQ(errorOf([] { resistances("cap_a\n"); }), "resistance.dat line 1: expected \"face R\" or \"face R Pd\": \"cap_a\"");
  EXPECT_EQ(errorOf([] { resistances("cap_a 1 2 3\n"); }),
    "resistance.dat line 1: expected \"face R\" or \"face R Pd\": \"cap_a 1 2 3\"");
  EXPECT_EQ(errorOf([] { resistances("cap_a -1\n"); }), "resistance.dat line 1: R of cap_a -1 is negative");
  EXPECT_EQ(errorOf([] { resistances("cap_a 1e999\n"); }), "resistance.dat line 1: R of cap_a \"1e999\" is not a number");
  EXPECT_EQ(errorOf([] { resistances("cap_a 1\n\ncap_a 2\n"); }), "resistance.dat line 3: face \"cap_a\" has a second entry");
  EXPECT_EQ(errorOf([] { resistances("\n# nothing\n"); }), "resistance.dat has no outlet");
}

TEST(OutletFiles, ConditionsGoToTheirEnds)
{
  const auto tree = bifurcation();
  const auto e = ends(tree);
  const auto names = nameOfEnd(matchCapsToEnds(tree, capDiscs(tree), mdl(DemoMdl)));
  const auto both = rcrt("2\n2\ncap_left\n100\n1e-4\n900\n0 0\n1 0\n2\ncap_right&up\n50\n2e-4\n450\n0 0\n1 0\n");
  const auto byEnd = outletConditionsByEnd(tree, names, both, true);
  ASSERT_EQ(byEnd.size(), 2u);
  EXPECT_DOUBLE_EQ(value(byEnd.at(e[1]), "Rd"), 900.0);
  EXPECT_DOUBLE_EQ(value(byEnd.at(e[2]), "Rd"), 450.0);
  EXPECT_EQ(errorOf([&] { outletConditionsByEnd(tree, names, { both[0] }, true); }),
    "the outlet \"cap_right&up\" has no boundary condition (no entry in the boundary-condition files)");
  EXPECT_EQ(outletConditionsByEnd(tree, names, { both[0] }, false).size(), 1u);
  EXPECT_EQ(errorOf([&] { outletConditionsByEnd(tree, names, resistances("cap_nowhere 5\n"), false); }),
    "the outlet \"cap_nowhere\" of the boundary conditions is not a cap face at an end of the centerlines");
  EXPECT_EQ(errorOf([&] { outletConditionsByEnd(tree, names, resistances("cap_in 5\n"), false); }),
    "\"cap_in\" has an outlet boundary condition but is the centerlines' inlet");
  EXPECT_EQ(errorOf([&] { outletConditionsByEnd(tree, names, { both[0], resistances("cap_left 5\n")[0] }, false); }),
    "the outlet \"cap_left\" has more than one boundary condition");
  std::map<int, std::string> unnamed = names;
  unnamed.erase(e[2]);
  const std::string message = errorOf([&] { outletConditionsByEnd(tree, unnamed, { both[0] }, true); });
  EXPECT_EQ(message.rfind("the outlet at (", 0), 0u) << message;
  EXPECT_NE(message.find(") is closed by no named cap face, so it has no boundary condition"), std::string::npos);
}

TEST(OutletFiles, BuiltModelUsesTheFilesValuesAndSplitsTheFlowByThem)
{
  const auto tree = bifurcation();
  const auto e = ends(tree);
  BuilderOptions options;
  options.inflow = 6.0;
  options.endNames = nameOfEnd(matchCapsToEnds(tree, capDiscs(tree), mdl(DemoMdl)));
  const auto files = rcrt("2\n2\ncap_left\n100\n1e-4\n900\n0 0\n1 0\n");
  auto conditions = files;
  conditions.push_back(resistances("cap_right&up 3000\n")[0]);
  options.outletConditions = outletConditionsByEnd(tree, options.endNames, conditions, true);
  const auto built = buildFromTree(tree, options);
  EXPECT_EQ(built.inlet, "cap_in");
  ASSERT_EQ(built.outlets.size(), 2u);
  std::map<std::string, const BoundaryCondition*> bcs;
  for (const auto& bc : built.model.boundaryConditions)
  {
    bcs[bc.name] = &bc;
  }
  ASSERT_EQ(bcs.count("cap_left"), 1u);
  EXPECT_EQ(bcs["cap_left"]->type, "RCR");
  EXPECT_DOUBLE_EQ(value(*bcs["cap_left"], "Rp"), 100.0);
  EXPECT_DOUBLE_EQ(value(*bcs["cap_left"], "C"), 1e-4);
  EXPECT_DOUBLE_EQ(value(*bcs["cap_left"], "Rd"), 900.0);
  EXPECT_EQ(bcs["cap_right&up"]->type, "RESISTANCE");
  EXPECT_DOUBLE_EQ(value(*bcs["cap_right&up"], "R"), 3000.0);
  EXPECT_EQ(bcs["cap_in"]->type, "FLOW");
  // Steady flow: both daughters see the junction pressure.
  const int left = tree.nodes()[e[1]].branches.front(), right = tree.nodes()[e[2]].branches.front();
  checkSteadySplit(built, left, right, { { left, 100.0 + 900.0 }, { right, 3000.0 } }, 6.0);
  // Saved as svZeroDSolver writes them: a constant Pd is a number; a varying one a series with t.
  const auto saved = toJson(built.model);
  for (const auto& bc : saved["boundary_conditions"])
  {
    if (bc["bc_name"] == "cap_left")
    {
      EXPECT_TRUE(bc["bc_values"]["Pd"].is_number()) << bc.dump();
    }
  }
  options.outletConditions.at(e[1]).parameters["Pd"] = ParameterValue({ 0.0, 0.5, 1.0 }, { 0.0, 100.0, 0.0 });
  const auto varying = buildFromTree(tree, options);
  const auto reread = parseModel(toJson(varying.model));
  for (const auto& bc : reread.boundaryConditions)
  {
    if (bc.name == "cap_left")
    {
      EXPECT_EQ(bc.parameters.at("Pd").times, (std::vector<double>{ 0.0, 0.5, 1.0 }));
      EXPECT_EQ(bc.parameters.at("Pd").values, (std::vector<double>{ 0.0, 100.0, 0.0 }));
    }
  }
  // An outlet condition for a node that is no outlet.
  options.outletConditions = { { e[0], conditions[0] } };
  EXPECT_EQ(errorOf([&] { buildFromTree(tree, options); }),
    "the boundary condition cap_left is given for tree node " + std::to_string(e[0]) + ", which is not an outlet");
}

TEST(OutletFiles, CoronaryOutletsTakeRaPlusRamPlusRvInSteadyFlow)
{
  const auto tree = bifurcation();
  const auto e = ends(tree);
  CoronaryValues coronary;
  coronary.Ra = 400.0;
  coronary.Ca = 2e-5;
  coronary.Ram = 600.0;
  coronary.Cim = 1e-4;
  coronary.Rv = 200.0;
  coronary.Pim = 5000.0; // no effect on the steady state
  coronary.Pv = 0.0;
  BuilderOptions options;
  options.inflow = 6.0;
  options.totalResistance = 500.0; // the other outlet's resistance (the only Murray outlet)
  options.outletConditions = { { e[1], BoundaryCondition::coronary("ignored", coronary) } };
  const auto built = buildFromTree(tree, options);
  const BoundaryCondition* bc = nullptr;
  for (const auto& b : built.model.boundaryConditions)
  {
    bc = b.type == "CORONARY" ? &b : bc;
  }
  ASSERT_NE(bc, nullptr);
  EXPECT_EQ(bc->name.rfind("OUTLET_", 0), 0u) << bc->name;
  EXPECT_DOUBLE_EQ(value(*bc, "Ra1"), 400.0);
  EXPECT_DOUBLE_EQ(value(*bc, "Ra2"), 600.0);
  EXPECT_DOUBLE_EQ(value(*bc, "Rv1"), 200.0);
  EXPECT_DOUBLE_EQ(value(*bc, "Cc"), 1e-4);
  // svZeroDSolver reads Pim as a series: the constant spans the cycle.
  EXPECT_EQ(bc->parameters.at("Pim").times, (std::vector<double>{ 0.0, 1.0 }));
  EXPECT_EQ(bc->parameters.at("Pim").values, (std::vector<double>{ 5000.0, 5000.0 }));
  const int left = tree.nodes()[e[1]].branches.front(), right = tree.nodes()[e[2]].branches.front();
  checkSteadySplit(built, left, right, { { left, 400.0 + 600.0 + 200.0 }, { right, 500.0 } }, 6.0);
}
