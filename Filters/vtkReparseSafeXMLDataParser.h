/**
 * @class vtkReparseSafeXMLDataParser
 * @brief vtkXMLDataParser with expat's reparse deferral turned off.
 *
 * Debian's libexpat 2.5.0 (bookworm security updates) backports expat 2.6's
 * "reparse deferral" (CVE-2023-52425). VTK 9.2's XML data parser stops feeding
 * expat at the start of the appended-data section and does not expect expat to
 * hold back tokens, so every file with appended data fails with "junk after
 * document element". Disabling the deferral on each parser restores the
 * behaviour VTK was written for; it is what expat's own documentation suggests
 * for applications that feed input in controlled chunks.
 */
#ifndef vtkReparseSafeXMLDataParser_h
#define vtkReparseSafeXMLDataParser_h

#include "vtkXMLDataParser.h"

#include "VesselMorphFiltersModule.h" // for export macro

class VESSELMORPHFILTERS_EXPORT vtkReparseSafeXMLDataParser : public vtkXMLDataParser
{
public:
  static vtkReparseSafeXMLDataParser* New();
  vtkTypeMacro(vtkReparseSafeXMLDataParser, vtkXMLDataParser);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkReparseSafeXMLDataParser() = default;
  ~vtkReparseSafeXMLDataParser() override = default;

  int CreateParser() override;

private:
  vtkReparseSafeXMLDataParser(const vtkReparseSafeXMLDataParser&) = delete;
  void operator=(const vtkReparseSafeXMLDataParser&) = delete;
};

#endif
