#ifndef fdas_postprocess_statistics_h
#define fdas_postprocess_statistics_h

#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <map>
#include <string>
#include <vector>

namespace fdas
{
  namespace Postprocess
  {
    /**
     * The statistics table: one row per statistics step, named columns
     * (with units in the name, e.g. "time", "u_y(A)"). Written as a
     * whitespace-separated text file with a commented header that plotting
     * scripts and tests read.
     */
    class Statistics
    {
    public:
      /// Sets @p column in the current row (creating the column on first use).
      void
      add_value(const std::string &column, const double value);

      /// Sets the text that the header prints after @p column's name (what
      /// the quantity is, where the name alone could mislead).
      void
      describe(const std::string &column, const std::string &text);

      /// Closes the current row.
      void
      end_row();

      /// Number of complete rows.
      std::size_t
      n_rows() const
      {
        return rows.size();
      }

      /// All values of @p column (NaN where a row lacks it); empty if unknown.
      std::vector<double>
      column(const std::string &name) const;

      /// True if the column exists.
      bool
      has_column(const std::string &name) const;

      /// Column names in order of creation.
      const std::vector<std::string> &
      column_names() const
      {
        return names;
      }

      /// Writes the whole table to @p filename.
      void
      write(const std::string &filename) const;

      /// Appends the rows not yet written to @p filename (the whole table the
      /// first time, or again if a new column appeared), so that writing after
      /// every step costs O(1) per row instead of O(rows).
      void
      append(const std::string &filename);

      /// The rows and columns for a checkpoint; after loading, the next
      /// append() rewrites the whole file (the rows of a resumed run).
      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &names &index &descriptions &rows &current;
        if constexpr (Archive::is_loading::value)
          rows_written = columns_written = 0;
      }

    private:
      std::vector<std::string>           names;
      std::map<std::string, std::size_t> index;
      std::map<std::string, std::string> descriptions;
      std::vector<std::vector<double>>   rows;
      std::vector<double>                current;
      std::size_t                        rows_written    = 0;
      std::size_t                        columns_written = 0;
    };
  } // namespace Postprocess
} // namespace fdas

#endif
