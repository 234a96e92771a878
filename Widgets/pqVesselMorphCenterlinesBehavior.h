/**
 * @class pqVesselMorphCenterlinesBehavior
 * @brief Connects a new VesselMorph tool's inputs to the right ports of the active object.
 *
 * A tool created from the Filters menu or the toolbar gets its Input from the active object's
 * active port. An input property with the hint `<VesselMorphPort name="Centerlines"/>` is
 * connected instead to the port of that name of the same producer (the Idealized Vessel
 * source, another VesselMorph tool), so tools chain with one click. Without such a port the
 * input is left for Edit > Change Input.
 */
#ifndef pqVesselMorphCenterlinesBehavior_h
#define pqVesselMorphCenterlinesBehavior_h

#include <QObject>

class pqPipelineSource;

class pqVesselMorphCenterlinesBehavior : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  explicit pqVesselMorphCenterlinesBehavior(QObject* parent = nullptr);
  ~pqVesselMorphCenterlinesBehavior() override;

  void startup();
  void shutdown();

private Q_SLOTS:
  void connectCenterlines(pqPipelineSource* source);

private:
  Q_DISABLE_COPY(pqVesselMorphCenterlinesBehavior)
};

#endif
