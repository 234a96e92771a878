/**
 * @class pqVesselMorphWidgetChoice
 * @brief Keeps the user's choice of showing a panel's 3D widget while the panel is hidden.
 *
 * ParaView 5.11 stores a widget's visibility when its panel is hidden; a VesselMorph tool's
 * panel has been deselected by then (its widget already hidden), so the widget would stay hidden
 * when the panel comes back. The owning widget calls panelHidden from hideEvent (before its
 * superclass's) and panelShown from showEvent (after its superclass's).
 */
#ifndef pqVesselMorphWidgetChoice_h
#define pqVesselMorphWidgetChoice_h

#include "pqInteractivePropertyWidget.h"

class pqVesselMorphWidgetChoice
{
public:
  void panelHidden(const pqInteractivePropertyWidget& widget)
  {
    if (!this->Hidden)
    {
      this->Wanted = widget.isWidgetVisible();
      this->Hidden = true;
    }
  }

  /** Shows the widget again if the user had it shown; true when the panel was hidden before. */
  bool panelShown(pqInteractivePropertyWidget& widget)
  {
    if (!this->Hidden)
    {
      return false;
    }
    this->Hidden = false;
    widget.setWidgetVisible(this->Wanted);
    return true;
  }

private:
  bool Hidden = false; // the panel is hidden: Wanted holds the user's choice
  bool Wanted = true;
};

#endif
