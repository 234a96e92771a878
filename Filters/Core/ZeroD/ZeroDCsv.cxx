#include "ZeroDCsv.h"

#include <charconv>

namespace vesselmorph::zerod
{

namespace
{

/// Appends ",value" in svZeroDSolver's format (scientific, 16 digits after the point);
/// std::to_chars gives the same text as iostream's std::scientific, several times faster.
void appendNumber(std::string& line, double value)
{
  char buffer[32];
  const auto end = std::to_chars(
    buffer, buffer + sizeof(buffer), value, std::chars_format::scientific, 16).ptr;
  line.push_back(',');
  line.append(buffer, end);
}

void appendValues(std::string& line, const Eigen::MatrixXd& values, const std::vector<int>& rows,
  int column, bool mean)
{
  for (int row : rows)
  {
    appendNumber(line, mean ? values.row(row).mean() : values(row, column));
  }
}

void writeRows(std::ostream& out, const Result& result, const std::string& name,
  const std::vector<int>& rows, std::string& line)
{
  const int columns = result.meanOnly ? 1 : static_cast<int>(result.times.size());
  for (int j = 0; j < columns; ++j)
  {
    line.assign(name);
    if (result.meanOnly)
    {
      line.push_back(',');
    }
    else
    {
      appendNumber(line, result.times[j]);
    }
    appendValues(line, result.y, rows, j, result.meanOnly);
    if (result.derivative)
    {
      appendValues(line, result.ydot, rows, j, result.meanOnly);
    }
    line.push_back('\n');
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
}

} // namespace

void writeCsv(const Result& result, std::ostream& out)
{
  std::string line;
  if (result.variableBased)
  {
    out << (result.derivative ? "name,time,y,ydot\n" : "name,time,y\n");
    for (size_t i = 0; i < result.variableNames.size(); ++i)
    {
      writeRows(out, result, result.variableNames[i], { static_cast<int>(i) }, line);
    }
  }
  else
  {
    out << "name,time,flow_in,flow_out,pressure_in,pressure_out";
    out << (result.derivative ? ",d_flow_in,d_flow_out,d_pressure_in,d_pressure_out\n" : "\n");
    for (const auto& vessel : result.vessels)
    {
      writeRows(out, result, vessel.name,
        { vessel.flowIn, vessel.flowOut, vessel.pressureIn, vessel.pressureOut }, line);
    }
  }
}

} // namespace vesselmorph::zerod
