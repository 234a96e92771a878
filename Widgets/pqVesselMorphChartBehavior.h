/**
 * @class pqVesselMorphChartBehavior
 * @brief Draws a ZeroDSimulation's pressures in mmHg when its results open in a line chart.
 *
 * The results table holds, per inlet and outlet, the flow (cm^3/s) and the pressure in dyn/cm^2
 * and in mmHg. Drawn together on one axis, the pressures of thousands of dyn/cm^2 flatten the
 * rest; a new line chart of ZeroDSimulation results draws only the "Pressure (mmHg) ..." series,
 * and the user ticks others in its display properties.
 */
#ifndef pqVesselMorphChartBehavior_h
#define pqVesselMorphChartBehavior_h

#include <QObject>

class pqRepresentation;

class pqVesselMorphChartBehavior : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  explicit pqVesselMorphChartBehavior(QObject* parent = nullptr);
  ~pqVesselMorphChartBehavior() override;

  void startup();
  void shutdown();

private Q_SLOTS:
  void representationAdded(pqRepresentation* representation);

private:
  void showPressures(pqRepresentation* representation);

  Q_DISABLE_COPY(pqVesselMorphChartBehavior)
};

#endif
