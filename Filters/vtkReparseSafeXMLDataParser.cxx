#include "vtkReparseSafeXMLDataParser.h"

#include "vtkObjectFactory.h"
#include "vtk_expat.h"

vtkStandardNewMacro(vtkReparseSafeXMLDataParser);

int vtkReparseSafeXMLDataParser::CreateParser()
{
  if (!this->Superclass::CreateParser())
  {
    return 0;
  }
#if VESSELMORPH_EXPAT_HAS_REPARSE_DEFERRAL
  XML_SetReparseDeferralEnabled(static_cast<XML_Parser>(this->Parser), XML_FALSE);
#endif
  return 1;
}

void vtkReparseSafeXMLDataParser::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ReparseDeferral: disabled\n";
}
