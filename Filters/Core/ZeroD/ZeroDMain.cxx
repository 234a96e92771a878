// vesselmorph-zerod: runs an svZeroDSolver-format JSON model and writes the CSV result.

#include "ZeroDCsv.h"
#include "ZeroDJson.h"
#include "ZeroDSolver.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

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
    // Never leave a half-written file in place of a good one: write aside, then rename.
    const std::string target = argv[2], partial = target + ".partial";
    std::ofstream out(partial);
    if (!out)
    {
      std::cerr << "vesselmorph-zerod: cannot write '" << target << "'\n";
      return 1;
    }
    vesselmorph::zerod::writeCsv(result, out);
    out.close();
    if (!out || std::rename(partial.c_str(), target.c_str()) != 0)
    {
      std::remove(partial.c_str());
      std::cerr << "vesselmorph-zerod: cannot write '" << target << "'\n";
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
