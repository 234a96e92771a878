/**
 * @class vtkStenosisFilter
 * @brief Narrows a vessel: wall vertices move toward their centerline projection.
 *
 * AreaReduction p means exactly this: the lumen cross-section area at the centre, measured
 * on the output surface by a plane section normal to the centerline, becomes (100 - p) % of
 * what it was, whatever the section's shape (each section is scaled about its centerline
 * point by f, its area by f^2). Along the centerline f returns to 1 with a Gaussian profile of
 * width Width (sigma), shifted to reach 1 exactly at 4 sigma, or a raised cosine reaching 1 at
 * 2 sigma; nothing farther along the vessel moves. Distances follow the tree, so vessels that
 * are only near in space are untouched. Center is snapped to the nearest centerline point.
 *
 * See vtkVesselMorphFilter for the inputs and outputs.
 */
#ifndef vtkStenosisFilter_h
#define vtkStenosisFilter_h

#include "vtkVesselMorphFilter.h"

#include <memory>

struct vtkStenosisReach;

class VESSELMORPHFILTERS_EXPORT vtkStenosisFilter : public vtkVesselMorphFilter
{
public:
  static vtkStenosisFilter* New();
  vtkTypeMacro(vtkStenosisFilter, vtkVesselMorphFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ProfileType
  {
    GAUSSIAN = 0,
    COSINE = 1
  };

  ///@{
  /** Centre of the stenosis (snapped to the nearest centerline point). */
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  ///@}

  ///@{
  /** Percent of the lumen area removed at the centre, 0 <= p < 100 (default 50); others fail the request. */
  vtkSetMacro(AreaReduction, double);
  vtkGetMacro(AreaReduction, double);
  ///@}

  ///@{
  /** Width sigma of the profile along the centerline, in model units (default 1). */
  vtkSetMacro(Width, double);
  vtkGetMacro(Width, double);
  ///@}

  ///@{
  /** Profile along the centerline: GAUSSIAN (default) or COSINE. */
  vtkSetClampMacro(Profile, int, GAUSSIAN, COSINE);
  vtkGetMacro(Profile, int);
  ///@}

protected:
  vtkStenosisFilter();
  ~vtkStenosisFilter() override;

  void MorphSurface(const vtkVesselMorphModel& model, vtkVesselMorphResult& result) override;
  std::string FoldingAdvice() const override;

  double Center[3] = { 0.0, 0.0, 0.0 };
  double AreaReduction = 50.0;
  double Width = 1.0;
  int Profile = GAUSSIAN;

private:
  std::unique_ptr<vtkStenosisReach> Reach;
  vtkStenosisFilter(const vtkStenosisFilter&) = delete;
  void operator=(const vtkStenosisFilter&) = delete;
};

#endif
