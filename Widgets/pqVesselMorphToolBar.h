/**
 * @class pqVesselMorphToolBar
 * @brief The "VesselMorph" toolbar: one button per source and filter of the plugin.
 *
 * Filters apply to the active pipeline object; they are enabled only when there is one.
 */
#ifndef pqVesselMorphToolBar_h
#define pqVesselMorphToolBar_h

#include <QToolBar>

class pqVesselMorphToolBar : public QToolBar
{
  Q_OBJECT
  typedef QToolBar Superclass;

public:
  explicit pqVesselMorphToolBar(QWidget* parent = nullptr);
  ~pqVesselMorphToolBar() override;

private:
  Q_DISABLE_COPY(pqVesselMorphToolBar)
};

#endif
