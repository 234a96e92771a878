/**
 * @class vtkAneurysmFilter
 * @brief Bulges a vessel wall: vertices in a sphere of influence move along their normals.
 *
 * Wall vertices with |x - c| < Radius move outward along their (smoothed, area-weighted)
 * vertex normal by Height * w / w_max with w = (1 - |x - c| / Radius)^Exponent, where w_max is
 * the weight of the wall vertex nearest the centre, so that vertex moves by exactly Height.
 * Vertices at or beyond Radius, and caps, do not move. With SnapToCenterline (default) the
 * centre moves to the nearest centerline point and the bulge is fusiform; off, a centre on or
 * near the wall makes a saccular, lopsided bulge. Apply it again for compound shapes.
 *
 * See vtkVesselMorphFilter for the inputs and outputs.
 */
#ifndef vtkAneurysmFilter_h
#define vtkAneurysmFilter_h

#include "vtkVesselMorphFilter.h"

#include <memory> // for std::unique_ptr

struct vtkAneurysmWall;

class VESSELMORPHFILTERS_EXPORT vtkAneurysmFilter : public vtkVesselMorphFilter
{
public:
  static vtkAneurysmFilter* New();
  vtkTypeMacro(vtkAneurysmFilter, vtkVesselMorphFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Centre of the sphere of influence. */
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  ///@}

  ///@{
  /** Move the centre to the nearest centerline point first (default on). */
  vtkSetMacro(SnapToCenterline, vtkTypeBool);
  vtkGetMacro(SnapToCenterline, vtkTypeBool);
  vtkBooleanMacro(SnapToCenterline, vtkTypeBool);
  ///@}

  ///@{
  /** Radius R of the sphere of influence (default 2). */
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /** Falloff exponent lambda (default 2). */
  vtkSetMacro(Exponent, double);
  vtkGetMacro(Exponent, double);
  ///@}

  ///@{
  /** Largest outward displacement, reached by the wall point nearest the centre (default 0.5). */
  vtkSetMacro(Height, double);
  vtkGetMacro(Height, double);
  ///@}

protected:
  vtkAneurysmFilter();
  ~vtkAneurysmFilter() override;

  void MorphSurface(const vtkVesselMorphModel& model, vtkVesselMorphResult& result) override;
  std::string FoldingAdvice() const override;

  double Center[3] = { 0.0, 0.0, 0.0 };
  vtkTypeBool SnapToCenterline = true;
  double Radius = 2.0;
  double Exponent = 2.0;
  double Height = 0.5;

private:
  std::unique_ptr<vtkAneurysmWall> Wall;

  vtkAneurysmFilter(const vtkAneurysmFilter&) = delete;
  void operator=(const vtkAneurysmFilter&) = delete;
};

#endif
