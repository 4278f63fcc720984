#include "flight/wind_tunnel_table.h"

#include <cmath>

#include "core/csv.h"
#include "core/error.h"

namespace skjump::flight {

WindTunnelTable ReadWindTunnelCsv(const std::filesystem::path& path) {
  const CsvTable csv = CsvTable::Read(path.string());
  WindTunnelTable table;
  table.name = path.string();
  std::array<size_t, 5> angle_columns{};
  for (int v = 0; v < 5; ++v) {
    const std::string& name = PostureVariableNames()[v];
    if (!csv.HasColumn(name))
      throw InputError(path.string(), "header", "has no column '" + name + "'",
                       "a wind-tunnel table needs alpha,theta,sigma,lambda,phi,S_L,S_D[,Q_M] (deg, m^2, m^3)");
    angle_columns[v] = csv.Column(name);
  }
  for (const char* name : {"S_L", "S_D"})
    if (!csv.HasColumn(name))
      throw InputError(path.string(), "header", std::string("has no column '") + name + "'",
                       "a wind-tunnel table needs alpha,theta,sigma,lambda,phi,S_L,S_D[,Q_M] (deg, m^2, m^3)");
  const size_t sl = csv.Column("S_L"), sd = csv.Column("S_D");
  const bool has_qm = csv.HasColumn("Q_M");
  const size_t qm = has_qm ? csv.Column("Q_M") : 0;
  const bool has_origin = csv.HasColumn("origin");
  const size_t origin = has_origin ? csv.Column("origin") : 0;
  table.has_moment = has_qm;
  for (size_t r = 0; r < csv.rows(); ++r) {
    const std::string where = "line " + std::to_string(csv.LineOf(r));
    WindTunnelRow row;
    std::array<double, 5> angles{};
    for (int v = 0; v < 5; ++v) {
      angles[v] = csv.Number(r, angle_columns[v]);
      if (!std::isfinite(angles[v]))
        throw InputError(path.string(), where, PostureVariableNames()[v] + " is empty", "every row needs all five angles");
    }
    row.posture = PostureFromArray(angles);
    row.S_L = csv.Number(r, sl);
    row.S_D = csv.Number(r, sd);
    if (!std::isfinite(row.S_L) || !std::isfinite(row.S_D))
      throw InputError(path.string(), where, "S_L or S_D is empty", "remove the row or fill in the value");
    row.Q_M = has_qm ? csv.Number(r, qm) : std::nan("");
    if (has_qm && !std::isfinite(row.Q_M)) table.has_moment = false;
    if (has_origin && !csv.Cell(r, origin).empty()) row.origin = csv.Cell(r, origin);
    table.rows.push_back(std::move(row));
  }
  if (table.rows.empty()) throw InputError(path.string(), "", "has no data rows");
  return table;
}

std::string WindTunnelCsv(const WindTunnelTable& table) {
  CsvWriter writer({"alpha", "theta", "sigma", "lambda", "phi", "S_L", "S_D", "Q_M", "origin"});
  for (const auto& row : table.rows) {
    const auto a = PostureArray(row.posture);
    writer.AddTextRow({FormatNumber(a[0]), FormatNumber(a[1]), FormatNumber(a[2]), FormatNumber(a[3]), FormatNumber(a[4]),
                       FormatNumber(row.S_L), FormatNumber(row.S_D), std::isfinite(row.Q_M) ? FormatNumber(row.Q_M) : "",
                       row.origin});
  }
  return writer.ToString();
}

}  // namespace skjump::flight
