#include <fdas/postprocess/statistics.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>

namespace fdas
{
  namespace Postprocess
  {
    void
    Statistics::add_value(const std::string &column, const double value)
    {
      auto it = index.find(column);
      if (it == index.end())
        {
          it = index.emplace(column, names.size()).first;
          names.push_back(column);
        }
      if (current.size() <= it->second)
        current.resize(it->second + 1,
                       std::numeric_limits<double>::quiet_NaN());
      current[it->second] = value;
    }

    void
    Statistics::describe(const std::string &column, const std::string &text)
    {
      descriptions[column] = text;
    }

    void
    Statistics::end_row()
    {
      current.resize(names.size(), std::numeric_limits<double>::quiet_NaN());
      rows.push_back(current);
      current.clear();
    }

    bool
    Statistics::has_column(const std::string &name) const
    {
      return index.count(name) > 0;
    }

    std::vector<double>
    Statistics::column(const std::string &name) const
    {
      std::vector<double> values;
      const auto          it = index.find(name);
      if (it == index.end())
        return values;
      for (const auto &row : rows)
        values.push_back(it->second < row.size() ?
                           row[it->second] :
                           std::numeric_limits<double>::quiet_NaN());
      return values;
    }

    void
    Statistics::append(const std::string &filename)
    {
      if (rows_written == 0 || columns_written != names.size())
        write(filename);
      else
        {
          std::ofstream out(filename, std::ios::app);
          out << std::setprecision(10);
          for (std::size_t r = rows_written; r < rows.size(); ++r)
            {
              for (std::size_t c = 0; c < names.size(); ++c)
                out << (c ? " " : "")
                    << (c < rows[r].size() ?
                          rows[r][c] :
                          std::numeric_limits<double>::quiet_NaN());
              out << '\n';
            }
        }
      rows_written    = rows.size();
      columns_written = names.size();
    }

    void
    Statistics::write(const std::string &filename) const
    {
      std::ofstream out(filename);
      for (std::size_t c = 0; c < names.size(); ++c)
        {
          const auto d = descriptions.find(names[c]);
          out << "# " << c + 1 << ": " << names[c]
              << (d != descriptions.end() ? "  (" + d->second + ")" : "")
              << '\n';
        }
      for (std::size_t c = 0; c < names.size(); ++c)
        out << (c ? " " : "") << names[c];
      out << '\n' << std::setprecision(10);
      for (const auto &row : rows)
        {
          for (std::size_t c = 0; c < names.size(); ++c)
            out << (c ? " " : "")
                << (c < row.size() ? row[c] :
                                     std::numeric_limits<double>::quiet_NaN());
          out << '\n';
        }
    }
  } // namespace Postprocess
} // namespace fdas
