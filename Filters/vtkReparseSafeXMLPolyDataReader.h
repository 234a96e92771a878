/**
 * @class vtkReparseSafeXMLPolyDataReader
 * @brief vtkXMLPolyDataReader that reads appended data with Debian's libexpat.
 *
 * Identical to its superclass but parses with vtkReparseSafeXMLDataParser. The
 * VesselMorph plugin puts it behind ParaView's own ".vtp" reader proxy, so
 * File > Open and OpenDataFile() read such files once the plugin is loaded.
 */
#ifndef vtkReparseSafeXMLPolyDataReader_h
#define vtkReparseSafeXMLPolyDataReader_h

#include "vtkXMLPolyDataReader.h"

#include "VesselMorphFiltersModule.h" // for export macro

class VESSELMORPHFILTERS_EXPORT vtkReparseSafeXMLPolyDataReader : public vtkXMLPolyDataReader
{
public:
  static vtkReparseSafeXMLPolyDataReader* New();
  vtkTypeMacro(vtkReparseSafeXMLPolyDataReader, vtkXMLPolyDataReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkReparseSafeXMLPolyDataReader() = default;
  ~vtkReparseSafeXMLPolyDataReader() override = default;

  void CreateXMLParser() override;

private:
  vtkReparseSafeXMLPolyDataReader(const vtkReparseSafeXMLPolyDataReader&) = delete;
  void operator=(const vtkReparseSafeXMLPolyDataReader&) = delete;
};

#endif
