/**
 * @class pqVesselMorphControlPoints
 * @brief The control points a VesselMorph tool reported (its ControlPointInformation), for widgets.
 *
 * Each one has its rest and current position, its role (as vtkVesselMorphResult numbers them:
 * free, pinned, dragged handle, in the region of influence) and its neighbour towards the inlet,
 * so the centerline between control points is known on the client, in client-server mode too.
 */
#ifndef pqVesselMorphControlPoints_h
#define pqVesselMorphControlPoints_h

#include <QVector>

#include <array>

class pqPipelineSource;
class vtkSMProperty;
class vtkSMProxy;

class pqVesselMorphControlPoints
{
public:
  enum Role
  {
    FREE = 0,
    PINNED = 1,
    HANDLE = 2,
    IN_REGION = 3
  };

  struct Point
  {
    std::array<double, 3> rest;
    std::array<double, 3> current;
    int role;
    int upstream; // -1 at the root
  };

  /** Fetches the information property of `tool` again. */
  void update(vtkSMProxy* tool, vtkSMProperty* information);

  const QVector<Point>& points() const { return this->Points; }
  bool empty() const { return this->Points.empty(); }

  /** The nearest point of the (rest) centerline, made of the segments to upstream neighbours. */
  std::array<double, 3> onCenterline(const std::array<double, 3>& p) const;

  /** The unpinned control point nearest to p (by current position), -1 when there is none. */
  int nearestUnpinned(const std::array<double, 3>& p) const;

  /**
   * Moves the tool's point property (e.g. its Center) onto the centerline and updates the tool,
   * when the tool is applied and unchanged since (a default or typed point off the vessel: the
   * tool used the nearest centerline point, so the widget shows and keeps it there).
   */
  void keepOnCenterline(pqPipelineSource* tool, vtkSMProperty* point) const;

  static double distance(const std::array<double, 3>& a, const std::array<double, 3>& b);

private:
  QVector<Point> Points;
};

#endif
