// The shape tools' quality check (CheckQuality): a morph that folds the surface or crushes its
// triangles warns and names the parameter to change; a mild one does not.
#include "vtkAneurysmFilter.h"
#include "vtkIdealizedVesselSource.h"
#include "vtkStenosisFilter.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <string>

namespace
{
/** Collects the warning messages an algorithm reports. */
class WarningCatcher : public vtkCommand
{
public:
  static WarningCatcher* New() { return new WarningCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    Messages += static_cast<const char*>(data);
    Messages += "\n";
  }
  std::string Messages;
};

/** The idealized vessel: a straight tube (radius 1, length 20) or a Y (trunk 10, daughters 8). */
vtkSmartPointer<vtkIdealizedVesselSource> vessel(int shape)
{
  auto source = vtkSmartPointer<vtkIdealizedVesselSource>::New();
  source->SetShape(shape);
  source->SetLength(shape == vtkIdealizedVesselSource::STRAIGHT ? 20.0 : 10.0);
  source->SetDaughterLength(8.0);
  source->SetResolution(48);
  source->Update();
  return source;
}

/** The warnings of one run of a morph filter on a vessel, with the quality check on or off. */
std::string warnings(vtkPolyDataAlgorithm* filter, vtkIdealizedVesselSource* source, bool check)
{
  vtkNew<WarningCatcher> catcher;
  filter->AddObserver(vtkCommand::WarningEvent, catcher);
  filter->SetInputConnection(0, source->GetOutputPort(0));
  filter->SetInputConnection(1, source->GetOutputPort(1));
  vtkVesselMorphFilter::SafeDownCast(filter)->SetCheckQuality(check);
  filter->Update();
  EXPECT_GT(filter->GetOutput()->GetNumberOfPoints(), 0) << "the morph failed";
  return catcher->Messages;
}

bool has(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

/** An aneurysm in the crotch of the Y (its junction is at z = 10.1): both daughters' inner walls bulge. */
vtkSmartPointer<vtkAneurysmFilter> crotchAneurysm(double z, double height)
{
  auto a = vtkSmartPointer<vtkAneurysmFilter>::New();
  a->SetCenter(0.0, 0.0, z);
  a->SetRadius(2.0);
  a->SetHeight(height);
  return a;
}
}

TEST(MorphQuality, FoldingAneurysmWarnsOfIntersectionsAndNamesTheParameters)
{
  auto y = vessel(vtkIdealizedVesselSource::BIFURCATION);
  const std::string messages = warnings(crotchAneurysm(11.6, 1.5), y, true);
  EXPECT_TRUE(has(messages, "Quality check:") && has(messages, "pairs of triangles intersect (0 before"))
    << messages;
  EXPECT_TRUE(has(messages, "lower Height or increase Radius")) << messages;
}

TEST(MorphQuality, OffByDefaultAndSilentWhenOff)
{
  auto a = crotchAneurysm(11.6, 1.5);
  EXPECT_FALSE(a->GetCheckQuality());
  auto y = vessel(vtkIdealizedVesselSource::BIFURCATION);
  EXPECT_FALSE(has(warnings(a, y, false), "Quality check"));
}

TEST(MorphQuality, MildAneurysmIsSilent)
{
  auto y = vessel(vtkIdealizedVesselSource::BIFURCATION);
  const std::string messages = warnings(crotchAneurysm(13.6, 0.3), y, true);
  EXPECT_TRUE(messages.empty()) << messages;
}

TEST(MorphQuality, SevereStenosisWarnsOfCrushedTriangles)
{
  auto tube = vessel(vtkIdealizedVesselSource::STRAIGHT);
  vtkNew<vtkStenosisFilter> severe;
  severe->SetCenter(0.0, 0.0, 10.0);
  severe->SetAreaReduction(95.0);
  severe->SetWidth(0.3);
  const std::string messages = warnings(severe, tube, true);
  EXPECT_TRUE(has(messages, "smallest angle of the moved triangles fell to")) << messages;
  EXPECT_TRUE(has(messages, "lower AreaReduction or increase Width")) << messages;

  vtkNew<vtkStenosisFilter> mild;
  mild->SetCenter(0.0, 0.0, 10.0);
  mild->SetAreaReduction(30.0);
  mild->SetWidth(1.5);
  const std::string none = warnings(mild, tube, true);
  EXPECT_TRUE(none.empty()) << none;
}
