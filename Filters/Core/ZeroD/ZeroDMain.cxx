// vesselmorph-zerod: runs an svZeroDSolver-format JSON model and writes the CSV result.

#include "ZeroDCsv.h"
#include "ZeroDJson.h"
#include "ZeroDSolver.h"

#include <fstream>
#include <iostream>

int main(int argc, char** argv)
{
  if (argc != 3)
  {
    std::cerr << "usage: vesselmorph-zerod INPUT.json OUTPUT.csv\n";
    return 2;
  }
  try
  {
    const vesselmorph::zerod::Model model = vesselmorph::zerod::readModelFile(argv[1]);
    const vesselmorph::zerod::Result result = vesselmorph::zerod::solve(model);
    std::ofstream out(argv[2]);
    if (!out)
    {
      std::cerr << "vesselmorph-zerod: cannot write '" << argv[2] << "'\n";
      return 1;
    }
    vesselmorph::zerod::writeCsv(result, out);
    if (!out.flush())
    {
      std::cerr << "vesselmorph-zerod: writing '" << argv[2] << "' failed\n";
      return 1;
    }
  }
  catch (const std::exception& error)
  {
    std::cerr << "vesselmorph-zerod: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
