/**
 * @class vtkReparseSafeXMLUnstructuredGridReader
 * @brief vtkXMLUnstructuredGridReader that reads appended data with Debian's libexpat.
 *
 * Identical to its superclass but parses with vtkReparseSafeXMLDataParser. The
 * VesselMorph plugin puts it behind ParaView's own ".vtu" reader proxy, so
 * File > Open and OpenDataFile() read such files once the plugin is loaded.
 */
#ifndef vtkReparseSafeXMLUnstructuredGridReader_h
#define vtkReparseSafeXMLUnstructuredGridReader_h

#include "vtkXMLUnstructuredGridReader.h"

#include "VesselMorphFiltersModule.h" // for export macro

class VESSELMORPHFILTERS_EXPORT vtkReparseSafeXMLUnstructuredGridReader : public vtkXMLUnstructuredGridReader
{
public:
  static vtkReparseSafeXMLUnstructuredGridReader* New();
  vtkTypeMacro(vtkReparseSafeXMLUnstructuredGridReader, vtkXMLUnstructuredGridReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkReparseSafeXMLUnstructuredGridReader() = default;
  ~vtkReparseSafeXMLUnstructuredGridReader() override = default;

  void CreateXMLParser() override;

private:
  vtkReparseSafeXMLUnstructuredGridReader(const vtkReparseSafeXMLUnstructuredGridReader&) = delete;
  void operator=(const vtkReparseSafeXMLUnstructuredGridReader&) = delete;
};

#endif
