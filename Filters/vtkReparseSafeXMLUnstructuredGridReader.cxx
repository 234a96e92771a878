#include "vtkReparseSafeXMLUnstructuredGridReader.h"

#include "vtkObjectFactory.h"
#include "vtkReparseSafeXMLDataParser.h"

vtkStandardNewMacro(vtkReparseSafeXMLUnstructuredGridReader);

void vtkReparseSafeXMLUnstructuredGridReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = vtkReparseSafeXMLDataParser::New();
}

void vtkReparseSafeXMLUnstructuredGridReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
