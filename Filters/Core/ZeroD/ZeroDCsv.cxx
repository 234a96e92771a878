#include "ZeroDCsv.h"

#include <iomanip>

namespace vesselmorph::zerod
{

namespace
{

/// Writes ",v" for each variable at one time column, or its mean over all columns.
void writeValues(std::ostream& out, const Eigen::MatrixXd& values, const std::vector<int>& rows,
  int column, bool mean)
{
  for (int row : rows)
  {
    out << ',' << (mean ? values.row(row).mean() : values(row, column));
  }
}

void writeRows(std::ostream& out, const Result& result, const std::string& name,
  const std::vector<int>& rows)
{
  const int columns = result.meanOnly ? 1 : static_cast<int>(result.times.size());
  for (int j = 0; j < columns; ++j)
  {
    out << name << ',';
    if (!result.meanOnly)
    {
      out << result.times[j];
    }
    writeValues(out, result.y, rows, j, result.meanOnly);
    if (result.derivative)
    {
      writeValues(out, result.ydot, rows, j, result.meanOnly);
    }
    out << '\n';
  }
}

} // namespace

void writeCsv(const Result& result, std::ostream& out)
{
  const auto flags = out.flags();
  const auto precision = out.precision();
  out << std::scientific << std::setprecision(16);
  if (result.variableBased)
  {
    out << (result.derivative ? "name,time,y,ydot\n" : "name,time,y\n");
    for (size_t i = 0; i < result.variableNames.size(); ++i)
    {
      writeRows(out, result, result.variableNames[i], { static_cast<int>(i) });
    }
  }
  else
  {
    out << "name,time,flow_in,flow_out,pressure_in,pressure_out";
    out << (result.derivative ? ",d_flow_in,d_flow_out,d_pressure_in,d_pressure_out\n" : "\n");
    for (const auto& vessel : result.vessels)
    {
      writeRows(out, result, vessel.name,
        { vessel.flowIn, vessel.flowOut, vessel.pressureIn, vessel.pressureOut });
    }
  }
  out.flags(flags);
  out.precision(precision);
}

} // namespace vesselmorph::zerod
