#include <deal.II/base/utilities.h>

#include <fdas/postprocess/vtk_xml.h>

#include <algorithm>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <zlib.h>

namespace fdas
{
  namespace Postprocess
  {
    namespace VtkXml
    {
      namespace
      {
        template <typename T>
        struct VtkType;
        template <>
        struct VtkType<double>
        {
          static constexpr const char *name = "Float64";
        };
        template <>
        struct VtkType<float>
        {
          static constexpr const char *name = "Float32";
        };
        template <>
        struct VtkType<std::int32_t>
        {
          static constexpr const char *name = "Int32";
        };
        template <>
        struct VtkType<std::int64_t>
        {
          static constexpr const char *name = "Int64";
        };
        template <>
        struct VtkType<std::uint8_t>
        {
          static constexpr const char *name = "UInt8";
        };

        // Uncompressed size of a block (the last one may be shorter).
        constexpr std::size_t block_size = std::size_t(1) << 20;

        bool
        little_endian()
        {
          const std::uint16_t one = 1;
          unsigned char       first;
          std::memcpy(&first, &one, 1);
          return first == 1;
        }

        // A value as ascii text (bytes as numbers, not characters).
        template <typename T>
        inline void
        put(std::ostream &out, const T v)
        {
          out << v;
        }
        template <>
        inline void
        put<std::uint8_t>(std::ostream &out, const std::uint8_t v)
        {
          out << static_cast<unsigned int>(v);
        }
      } // namespace


      Format
      parse_format(const std::string &name)
      {
        if (name == "ascii")
          return Format::ascii;
        if (name == "binary")
          return Format::binary;
        throw std::invalid_argument("unknown VTK format '" + name + "'");
      }


      std::string
      file_attributes(const Format format)
      {
        if (format == Format::ascii)
          return "";
        return std::string(" byte_order=\"") +
               (little_endian() ? "LittleEndian" : "BigEndian") +
               "\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"";
      }


      std::string
      base64(const unsigned char *data, const std::size_t n)
      {
        return dealii::Utilities::encode_base64(
          std::vector<unsigned char>(data, data + n));
      }


      template <typename T>
      void
      write_data_array(std::ostream         &out,
                       const Format          format,
                       const std::string    &name,
                       const unsigned int    n_components,
                       const std::vector<T> &values,
                       const int             compression_level)
      {
        if (compression_level < 0 || compression_level > 9)
          throw std::invalid_argument("zlib compression level " +
                                      std::to_string(compression_level) +
                                      " is not in 0-9");
        out << "<DataArray type=\"" << VtkType<T>::name << '"';
        if (!name.empty())
          out << " Name=\"" << name << '"';
        if (n_components > 0)
          out << " NumberOfComponents=\"" << n_components << '"';
        out << " format=\"" << (format == Format::ascii ? "ascii" : "binary")
            << "\">\n";
        if (format == Format::ascii)
          {
            for (const T v : values)
              {
                put(out, v);
                out << ' ';
              }
          }
        else
          {
            const auto *bytes =
              reinterpret_cast<const unsigned char *>(values.data());
            const std::size_t n_bytes = values.size() * sizeof(T);
            const std::size_t n_blocks =
              (n_bytes + block_size - 1) / block_size;
            std::vector<std::uint64_t> header(3 + n_blocks);
            header[0] = n_blocks;
            header[1] = block_size;
            header[2] =
              (n_blocks == 0 ? 0 : n_bytes - (n_blocks - 1) * block_size);
            std::vector<unsigned char> compressed;
            std::vector<unsigned char> block(compressBound(block_size));
            for (std::size_t b = 0; b < n_blocks; ++b)
              {
                const std::size_t begin = b * block_size;
                const std::size_t size  = std::min(block_size, n_bytes - begin);
                uLongf            length = block.size();
                const int         status = compress2(block.data(),
                                             &length,
                                             bytes + begin,
                                             size,
                                             compression_level);
                if (status != Z_OK)
                  throw std::runtime_error(
                    "zlib failed to compress a VTK data array (" + name +
                    "): error " + std::to_string(status));
                header[3 + b] = length;
                compressed.insert(compressed.end(),
                                  block.begin(),
                                  block.begin() + length);
              }
            out << base64(reinterpret_cast<const unsigned char *>(
                            header.data()),
                          header.size() * sizeof(std::uint64_t))
                << base64(compressed.data(), compressed.size());
          }
        out << "\n</DataArray>\n";
      }


      template void
      write_data_array<double>(std::ostream &,
                               const Format,
                               const std::string &,
                               const unsigned int,
                               const std::vector<double> &,
                               const int);
      template void
      write_data_array<float>(std::ostream &,
                              const Format,
                              const std::string &,
                              const unsigned int,
                              const std::vector<float> &,
                              const int);
      template void
      write_data_array<std::int32_t>(std::ostream &,
                                     const Format,
                                     const std::string &,
                                     const unsigned int,
                                     const std::vector<std::int32_t> &,
                                     const int);
      template void
      write_data_array<std::int64_t>(std::ostream &,
                                     const Format,
                                     const std::string &,
                                     const unsigned int,
                                     const std::vector<std::int64_t> &,
                                     const int);
      template void
      write_data_array<std::uint8_t>(std::ostream &,
                                     const Format,
                                     const std::string &,
                                     const unsigned int,
                                     const std::vector<std::uint8_t> &,
                                     const int);

      void
      write_time_field(std::ostream &out, const double time)
      {
        // Ascii in any file (the format is per array); 17 digits round-trip.
        std::ostringstream t;
        t << std::setprecision(17) << time;
        out << "<FieldData>\n<DataArray type=\"Float64\" Name=\"TIME\" "
               "NumberOfTuples=\"1\" format=\"ascii\">"
            << t.str() << "</DataArray>\n</FieldData>\n";
      }
    } // namespace VtkXml
  }   // namespace Postprocess
} // namespace fdas
