#ifndef fdas_postprocess_vtk_xml_h
#define fdas_postprocess_vtk_xml_h

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace fdas
{
  namespace Postprocess
  {
    /**
     * Pieces of VTK XML files (.vtr, .vtu) written without VTK: the
     * <DataArray> elements in either of two encodings.
     *
     * ascii: the values as text (the stream's precision), separated by
     * spaces. binary: the values in the machine's byte order, split into
     * blocks of at most 1 MiB, each compressed with zlib; the element holds
     * the base64 of the header (UInt64 numbers: the number of blocks, the
     * block size, the size of the last block, the compressed size of each
     * block) followed by the base64 of the compressed blocks (zlib level
     * 'compression_level', 0-9), as VTK's
     * vtkZLibDataCompressor (and deal.II's VTU writer, with one block and a
     * UInt32 header) writes it; the <VTKFile> element must carry
     * file_attributes().
     */
    namespace VtkXml
    {
      /// The encoding of the data arrays.
      enum class Format
      {
        ascii,
        binary
      };

      /// "ascii" or "binary" (the parameter value) to Format.
      Format
      parse_format(const std::string &name);

      /// The attributes the <VTKFile> element needs for @p format (with a
      /// leading space; empty for ascii).
      std::string
      file_attributes(const Format format);

      /**
       * Writes <DataArray type="..." [Name="NAME"] [NumberOfComponents="N"]
       * format="..."> with @p values (component fastest) and its closing
       * tag. T is double (Float64), float (Float32), std::int32_t (Int32),
       * std::int64_t (Int64) or std::uint8_t (UInt8). An empty @p name writes
       * no Name (coordinates, points); @p n_components = 0 writes no
       * NumberOfComponents. @p compression_level is zlib's (0: stored, 1:
       * fastest, 9: smallest; binary only; costs in doc/output_cost.md).
       */
      template <typename T>
      void
      write_data_array(std::ostream         &out,
                       const Format          format,
                       const std::string    &name,
                       const unsigned int    n_components,
                       const std::vector<T> &values,
                       const int             compression_level);

      /// Writes <FieldData> with the Float64 TIME = @p time (the field
      /// ParaView shows as the time of a file read on its own).
      void
      write_time_field(std::ostream &out, const double time);

      /// The base64 text (RFC 4648, with padding) of @p n bytes at @p data.
      std::string
      base64(const unsigned char *data, const std::size_t n);
    } // namespace VtkXml
  }   // namespace Postprocess
} // namespace fdas

#endif
