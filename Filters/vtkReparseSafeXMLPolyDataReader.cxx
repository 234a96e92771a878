#include "vtkReparseSafeXMLPolyDataReader.h"

#include "vtkObjectFactory.h"
#include "vtkReparseSafeXMLDataParser.h"

vtkStandardNewMacro(vtkReparseSafeXMLPolyDataReader);

void vtkReparseSafeXMLPolyDataReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = vtkReparseSafeXMLDataParser::New();
}

void vtkReparseSafeXMLPolyDataReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
