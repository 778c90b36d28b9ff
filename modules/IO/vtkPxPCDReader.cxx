// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxPCDReader.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPxPCDReader);

namespace
{
double fieldValue(const std::uint8_t* p, std::uint8_t datatype)
{
  switch (datatype)
  {
    case pcl::PCLPointField::INT8:
      return *reinterpret_cast<const std::int8_t*>(p);
    case pcl::PCLPointField::UINT8:
      return *p;
    case pcl::PCLPointField::INT16:
    {
      std::int16_t v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    case pcl::PCLPointField::UINT16:
    {
      std::uint16_t v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    case pcl::PCLPointField::INT32:
    {
      std::int32_t v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    case pcl::PCLPointField::UINT32:
    {
      std::uint32_t v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    case pcl::PCLPointField::FLOAT32:
    {
      float v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    case pcl::PCLPointField::FLOAT64:
    {
      double v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    default:
      return 0.0;
  }
}

/**
 * PCL 1.13's PCDReader crashes on some malformed files (seen with garbage input), so the
 * header is checked here first, following the PCD v0.7 specification: known keys only,
 * FIELDS/SIZE/TYPE/COUNT of one length, WIDTH x HEIGHT = POINTS, and enough data bytes for
 * binary and binary_compressed files. Returns "" or the problem.
 */
std::string checkPcdHeader(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot be opened";
  }
  const std::set<std::string> keys = { "VERSION",
    "FIELDS",
    "COLUMNS",
    "SIZE",
    "TYPE",
    "COUNT",
    "WIDTH",
    "HEIGHT",
    "VIEWPOINT",
    "POINTS",
    "DATA" };
  std::map<std::string, std::vector<std::string>> header;
  std::string line;
  int lineNumber = 0;
  std::streamoff headerBytes = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    headerBytes += static_cast<std::streamoff>(line.size()) + 1;
    if (headerBytes > (1 << 20) || lineNumber > 1000)
    {
      return "no PCD header found (no DATA line in the first lines)";
    }
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    for (unsigned char c : line)
    {
      if (c < 0x20 && c != '\t')
      {
        return "line " + std::to_string(lineNumber) + " of the header is not text";
      }
    }
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (!keys.count(key))
    {
      return "line " + std::to_string(lineNumber) + ": unexpected header entry '" +
             key.substr(0, 32) + "'";
    }
    std::vector<std::string> values;
    for (std::string v; words >> v;)
    {
      values.push_back(v);
    }
    header[key == "COLUMNS" ? "FIELDS" : key] = values;
    if (key == "DATA")
    {
      break;
    }
  }
  for (const char* required : { "FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "DATA" })
  {
    if (!header.count(required))
    {
      return std::string("the header has no ") + required + " line";
    }
  }
  const std::size_t nFields = header["FIELDS"].size();
  if (nFields == 0 || header["SIZE"].size() != nFields || header["TYPE"].size() != nFields ||
      (header.count("COUNT") && header["COUNT"].size() != nFields))
  {
    return "FIELDS, SIZE, TYPE and COUNT do not have the same number of entries";
  }
  std::size_t pointStep = 0;
  try
  {
    for (std::size_t i = 0; i < nFields; ++i)
    {
      const int size = std::stoi(header["SIZE"][i]);
      const std::string& type = header["TYPE"][i];
      const int count = header.count("COUNT") ? std::stoi(header["COUNT"][i]) : 1;
      if ((size != 1 && size != 2 && size != 4 && size != 8) ||
          (type != "I" && type != "U" && type != "F") || count < 1)
      {
        return "field '" + header["FIELDS"][i] + "' has an invalid SIZE, TYPE or COUNT";
      }
      pointStep += static_cast<std::size_t>(size) * count;
    }
    const long long width = std::stoll(header["WIDTH"].at(0));
    const long long height = std::stoll(header["HEIGHT"].at(0));
    if (width < 0 || height < 1)
    {
      return "WIDTH and HEIGHT must be positive";
    }
    const long long points =
      header.count("POINTS") ? std::stoll(header["POINTS"].at(0)) : width * height;
    if (points != width * height)
    {
      return "POINTS (" + std::to_string(points) + ") is not WIDTH x HEIGHT";
    }
    const std::string data = header["DATA"].at(0);
    in.clear();
    in.seekg(0, std::ios::end);
    const std::streamoff remaining = in.tellg() - headerBytes;
    if (data == "binary")
    {
      if (remaining < static_cast<std::streamoff>(points * static_cast<long long>(pointStep)))
      {
        return "the binary data is shorter than POINTS x point size (truncated file?)";
      }
    }
    else if (data == "binary_compressed")
    {
      std::uint32_t sizes[2] = { 0, 0 };
      in.seekg(headerBytes);
      in.read(reinterpret_cast<char*>(sizes), sizeof sizes);
      if (!in || sizes[0] > remaining - 8 ||
          sizes[1] != static_cast<std::uint64_t>(points) * pointStep)
      {
        return "the compressed data sizes do not match the header (truncated file?)";
      }
    }
    else if (data != "ascii")
    {
      return "DATA must be ascii, binary or binary_compressed (is '" + data.substr(0, 32) + "')";
    }
  }
  catch (const std::exception&)
  {
    return "the header has a non-numeric SIZE, COUNT, WIDTH, HEIGHT or POINTS";
  }
  return {};
}

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& cloud, const char* name)
{
  for (const auto& f : cloud.fields)
  {
    if (f.name == name)
    {
      return &f;
    }
  }
  return nullptr;
}
} // namespace

vtkPxPCDReader::vtkPxPCDReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPxPCDReader::~vtkPxPCDReader() = default;

void vtkPxPCDReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "SkippedPoints: " << this->SkippedPoints << "\n";
}

int vtkPxPCDReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->SkippedPoints = 0;
  if (this->FileName.empty())
  {
    vtkErrorMacro("No file name was set");
    return 0;
  }

  const std::string problem = checkPcdHeader(this->FileName);
  if (!problem.empty())
  {
    vtkErrorMacro("Not a valid PCD file: " << problem);
    return 0;
  }
  // PCL prints its own errors to stderr; we report through VTK's error events instead.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PCLPointCloud2 cloud;
  pcl::PCDReader reader;
  int result = -1;
  try
  {
    result = reader.read(this->FileName, cloud);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("PCL could not parse " << this->FileName << ": " << e.what());
    return 0;
  }
  if (result < 0)
  {
    vtkErrorMacro("PCL could not parse " << this->FileName << " (not a valid PCD file)");
    return 0;
  }
  const pcl::PCLPointField* fx = findField(cloud, "x");
  const pcl::PCLPointField* fy = findField(cloud, "y");
  const pcl::PCLPointField* fz = findField(cloud, "z");
  if (!fx || !fy || !fz)
  {
    vtkErrorMacro("The point cloud has no x, y and z fields");
    return 0;
  }
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (cloud.data.size() < n * cloud.point_step)
  {
    vtkErrorMacro("The point data is shorter than the header announces");
    return 0;
  }
  this->UpdateProgress(0.5);

  const pcl::PCLPointField* nx = findField(cloud, "normal_x");
  const pcl::PCLPointField* ny = findField(cloud, "normal_y");
  const pcl::PCLPointField* nz = findField(cloud, "normal_z");
  const pcl::PCLPointField* rgb = findField(cloud, "rgb");
  if (!rgb)
  {
    rgb = findField(cloud, "rgba");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->Allocate(static_cast<vtkIdType>(n));
  vtkSmartPointer<vtkFloatArray> normals;
  if (nx && ny && nz)
  {
    normals = vtkSmartPointer<vtkFloatArray>::New();
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
  }
  vtkSmartPointer<vtkUnsignedCharArray> colors;
  if (rgb)
  {
    colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colors->SetName("RGB");
    colors->SetNumberOfComponents(3);
  }
  struct Scalar
  {
    const pcl::PCLPointField* Field;
    vtkSmartPointer<vtkFloatArray> Array;
  };
  std::vector<Scalar> scalars;
  for (const auto& f : cloud.fields)
  {
    if (&f == fx || &f == fy || &f == fz || &f == nx || &f == ny || &f == nz || &f == rgb ||
        f.count != 1 || f.name == "_")
    {
      continue;
    }
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName(f.name.c_str());
    scalars.push_back({ &f, array });
  }

  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint8_t* base = cloud.data.data() + i * cloud.point_step;
    const double x = fieldValue(base + fx->offset, fx->datatype);
    const double y = fieldValue(base + fy->offset, fy->datatype);
    const double z = fieldValue(base + fz->offset, fz->datatype);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    {
      ++this->SkippedPoints;
      continue;
    }
    points->InsertNextPoint(x, y, z);
    if (normals)
    {
      normals->InsertNextTuple3(fieldValue(base + nx->offset, nx->datatype),
        fieldValue(base + ny->offset, ny->datatype),
        fieldValue(base + nz->offset, nz->datatype));
    }
    if (colors)
    {
      // PCL packs colour as 0x00RRGGBB (or 0xAARRGGBB) in a 32-bit field stored as a float.
      std::uint32_t packed;
      std::memcpy(&packed, base + rgb->offset, sizeof packed);
      colors->InsertNextTuple3((packed >> 16) & 0xff, (packed >> 8) & 0xff, packed & 0xff);
    }
    for (auto& s : scalars)
    {
      s.Array->InsertNextValue(
        static_cast<float>(fieldValue(base + s.Field->offset, s.Field->datatype)));
    }
  }

  const vtkIdType kept = points->GetNumberOfPoints();
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(kept, kept);
  for (vtkIdType i = 0; i < kept; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  if (normals)
  {
    output->GetPointData()->SetNormals(normals);
  }
  if (colors)
  {
    output->GetPointData()->SetScalars(colors);
  }
  for (auto& s : scalars)
  {
    output->GetPointData()->AddArray(s.Array);
  }
  this->UpdateProgress(1.0);
  return 1;
}
