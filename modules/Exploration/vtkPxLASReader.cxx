// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxLASReader.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedShortArray.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkPxLASReader);

namespace
{
template<typename T>
T get(const unsigned char* p)
{
  T v;
  std::memcpy(&v, p, sizeof v); // LAS is little-endian, as is every platform Parallax runs on
  return v;
}

std::string text(const unsigned char* p, std::size_t n)
{
  std::string s(reinterpret_cast<const char*>(p), n);
  s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
  while (!s.empty() && s.back() == ' ')
  {
    s.pop_back();
  }
  return s;
}

/** Minimum record length of each point data format (LAS 1.4 R15, tables 7-17). */
int minimumRecordLength(int format)
{
  static const int lengths[] = { 20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67 };
  return format >= 0 && format <= 10 ? lengths[format] : -1;
}

bool hasGpsTime(int format)
{
  return format == 1 || format >= 3;
}

/** Byte offset of the RGB triple, or -1. */
int rgbOffset(int format)
{
  switch (format)
  {
    case 2:
      return 20;
    case 3:
    case 5:
      return 28;
    case 7:
    case 8:
    case 10:
      return 30;
    default:
      return -1;
  }
}
} // namespace

vtkPxLASReader::vtkPxLASReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPxLASReader::~vtkPxLASReader() = default;

int vtkPxLASReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out)
{
  vtkPolyData* output = vtkPolyData::GetData(out);
  std::ifstream in(this->FileName, std::ios::binary);
  if (!in)
  {
    vtkErrorMacro("cannot open " << this->FileName);
    return 0;
  }
  std::error_code ec;
  const auto fileSize = static_cast<std::uint64_t>(std::filesystem::file_size(this->FileName, ec));
  unsigned char h[375] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  const auto got = static_cast<std::size_t>(in.gcount());
  in.clear();
  if (got < 227 || std::memcmp(h, "LASF", 4) != 0)
  {
    vtkErrorMacro("not a LAS file (no 'LASF' signature and 227-byte header)");
    return 0;
  }
  this->VersionMajor = h[24];
  this->VersionMinor = h[25];
  this->SystemIdentifier = text(h + 26, 32);
  this->GeneratingSoftware = text(h + 58, 32);
  const int headerSize = get<std::uint16_t>(h + 94);
  const std::uint32_t pointOffset = get<std::uint32_t>(h + 96);
  this->NumberOfVariableLengthRecords = static_cast<int>(get<std::uint32_t>(h + 100));
  // Bits 6 and 7 of the format byte flag LAZ compression (laszip).
  const int formatByte = h[104];
  this->PointDataFormat = formatByte & 0x3f;
  this->PointDataRecordLength = get<std::uint16_t>(h + 105);
  std::uint64_t count = get<std::uint32_t>(h + 107);
  for (int i = 0; i < 3; ++i)
  {
    this->Scale[i] = get<double>(h + 131 + 8 * i);
    this->Offset[i] = get<double>(h + 155 + 8 * i);
    this->HeaderBounds[2 * i + 1] = get<double>(h + 179 + 16 * i);
    this->HeaderBounds[2 * i] = get<double>(h + 187 + 16 * i);
  }
  const int minor = this->VersionMinor;
  if (this->VersionMajor != 1 || minor > 4)
  {
    vtkErrorMacro(
      "LAS version " << this->VersionMajor << "." << minor << " is not supported (1.0 to 1.4 are)");
    return 0;
  }
  if (minor >= 4 && got >= 255)
  {
    const auto count64 = get<std::uint64_t>(h + 247);
    if (count == 0 || count64 > count)
    {
      count = count64;
    }
  }
  if (formatByte & 0xc0)
  {
    vtkErrorMacro("the points are LAZ-compressed (point format byte "
                  << formatByte << "); decompress with laszip first");
    return 0;
  }
  const int format = this->PointDataFormat;
  const int maxFormat = minor <= 1 ? 1 : (minor == 2 ? 3 : (minor == 3 ? 5 : 10));
  if (minimumRecordLength(format) < 0 || format > maxFormat)
  {
    vtkErrorMacro("point data format " << format << " is not defined in LAS 1." << minor);
    return 0;
  }
  if (this->PointDataRecordLength < minimumRecordLength(format))
  {
    vtkErrorMacro("point record length " << this->PointDataRecordLength << " is shorter than "
                                         << minimumRecordLength(format)
                                         << " bytes, the size of format " << format);
    return 0;
  }
  if (headerSize < 227 || pointOffset < static_cast<std::uint32_t>(headerSize))
  {
    vtkErrorMacro(
      "inconsistent header: header size " << headerSize << ", offset to points " << pointOffset);
    return 0;
  }
  for (double s : this->Scale)
  {
    if (!(s > 0.0) || !std::isfinite(s))
    {
      vtkErrorMacro("invalid coordinate scale factor " << s);
      return 0;
    }
  }
  const std::uint64_t recordLength = static_cast<std::uint64_t>(this->PointDataRecordLength);
  if (fileSize < pointOffset || (fileSize - pointOffset) / recordLength < count)
  {
    vtkErrorMacro("truncated: the header announces " << count << " points of " << recordLength
                                                     << " bytes from byte " << pointOffset
                                                     << ", the file has " << fileSize << " bytes");
    return 0;
  }
  this->NumberOfPointRecords = static_cast<vtkIdType>(count);
  const auto n = static_cast<vtkIdType>(count);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto makeArray = [n](auto array, const char* name, int components = 1)
  {
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(n);
    return array;
  };
  auto intensity = makeArray(vtkSmartPointer<vtkUnsignedShortArray>::New(), "Intensity");
  auto returnNumber = makeArray(vtkSmartPointer<vtkUnsignedCharArray>::New(), "ReturnNumber");
  auto returns = makeArray(vtkSmartPointer<vtkUnsignedCharArray>::New(), "NumberOfReturns");
  auto classification = makeArray(vtkSmartPointer<vtkUnsignedCharArray>::New(), "Classification");
  auto scanAngle = makeArray(vtkSmartPointer<vtkFloatArray>::New(), "ScanAngle");
  auto userData = makeArray(vtkSmartPointer<vtkUnsignedCharArray>::New(), "UserData");
  auto source = makeArray(vtkSmartPointer<vtkUnsignedShortArray>::New(), "PointSourceId");
  vtkSmartPointer<vtkDoubleArray> gps;
  if (hasGpsTime(format))
  {
    gps = makeArray(vtkSmartPointer<vtkDoubleArray>::New(), "GpsTime");
  }
  const int rgbAt = rgbOffset(format);
  std::vector<std::uint16_t> rgb16;
  if (rgbAt >= 0)
  {
    rgb16.resize(3 * static_cast<std::size_t>(n));
  }
  vtkSmartPointer<vtkUnsignedShortArray> nir;
  if (format == 8 || format == 10)
  {
    nir = makeArray(vtkSmartPointer<vtkUnsignedShortArray>::New(), "NIR");
  }
  const bool extended = format >= 6;

  in.seekg(static_cast<std::streamoff>(pointOffset));
  const std::size_t chunk = 65536;
  std::vector<unsigned char> buffer(chunk * recordLength);
  std::uint16_t rgbMax = 0;
  for (vtkIdType first = 0; first < n; first += static_cast<vtkIdType>(chunk))
  {
    const auto m = static_cast<std::size_t>(std::min<vtkIdType>(n - first, chunk));
    in.read(reinterpret_cast<char*>(buffer.data()), static_cast<std::streamsize>(m * recordLength));
    if (static_cast<std::size_t>(in.gcount()) != m * recordLength)
    {
      vtkErrorMacro("truncated point records after point " << first);
      return 0;
    }
    for (std::size_t k = 0; k < m; ++k)
    {
      const unsigned char* r = buffer.data() + k * recordLength;
      const vtkIdType i = first + static_cast<vtkIdType>(k);
      points->SetPoint(i,
        get<std::int32_t>(r) * this->Scale[0] + this->Offset[0],
        get<std::int32_t>(r + 4) * this->Scale[1] + this->Offset[1],
        get<std::int32_t>(r + 8) * this->Scale[2] + this->Offset[2]);
      intensity->SetValue(i, get<std::uint16_t>(r + 12));
      if (extended)
      {
        returnNumber->SetValue(i, r[14] & 0x0f);
        returns->SetValue(i, (r[14] >> 4) & 0x0f);
        classification->SetValue(i, r[16]);
        userData->SetValue(i, r[17]);
        scanAngle->SetValue(i, static_cast<float>(get<std::int16_t>(r + 18) * 0.006));
        source->SetValue(i, get<std::uint16_t>(r + 20));
        gps->SetValue(i, get<double>(r + 22));
      }
      else
      {
        returnNumber->SetValue(i, r[14] & 0x07);
        returns->SetValue(i, (r[14] >> 3) & 0x07);
        classification->SetValue(i, r[15]);
        scanAngle->SetValue(i, static_cast<float>(static_cast<std::int8_t>(r[16])));
        userData->SetValue(i, r[17]);
        source->SetValue(i, get<std::uint16_t>(r + 18));
        if (gps)
        {
          gps->SetValue(i, get<double>(r + 20));
        }
      }
      if (rgbAt >= 0)
      {
        for (int c = 0; c < 3; ++c)
        {
          const auto v = get<std::uint16_t>(r + rgbAt + 2 * c);
          rgb16[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(c)] = v;
          rgbMax = std::max(rgbMax, v);
        }
      }
      if (nir)
      {
        nir->SetValue(i, get<std::uint16_t>(r + 36));
      }
    }
    this->UpdateProgress(static_cast<double>(first + static_cast<vtkIdType>(m)) / n);
  }

  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  verts->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetVerts(verts);
  vtkPointData* pd = output->GetPointData();
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{
         intensity, returnNumber, returns, classification, scanAngle, userData, source })
  {
    pd->AddArray(a);
  }
  if (gps)
  {
    pd->AddArray(gps);
  }
  if (nir)
  {
    pd->AddArray(nir);
  }
  if (rgbAt >= 0)
  {
    // The specification says 16 bits per channel; some writers store 8-bit values as they are.
    const int shift = rgbMax > 255 ? 8 : 0;
    auto colours = makeArray(vtkSmartPointer<vtkUnsignedCharArray>::New(), "RGB", 3);
    for (std::size_t k = 0; k < rgb16.size(); ++k)
    {
      colours->SetValue(static_cast<vtkIdType>(k), static_cast<unsigned char>(rgb16[k] >> shift));
    }
    pd->SetScalars(colours);
  }
  return 1;
}

void vtkPxLASReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Version: " << this->VersionMajor << "." << this->VersionMinor << "\n";
  os << indent << "PointDataFormat: " << this->PointDataFormat << "\n";
  os << indent << "PointDataRecordLength: " << this->PointDataRecordLength << "\n";
  os << indent << "NumberOfPointRecords: " << this->NumberOfPointRecords << "\n";
  os << indent << "Scale: " << this->Scale[0] << " " << this->Scale[1] << " " << this->Scale[2]
     << "\n";
  os << indent << "Offset: " << this->Offset[0] << " " << this->Offset[1] << " " << this->Offset[2]
     << "\n";
}
