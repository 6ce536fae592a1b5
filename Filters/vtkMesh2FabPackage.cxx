#include "vtkMesh2FabPackage.h"

#include "vtkMesh2FabArrayNames.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVariant.h"
#include "vtkXMLPolyDataWriter.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <string>

namespace mesh2fab
{

std::string csvQuote(const std::string& text)
{
  if (text.find_first_of(",\"\n") == std::string::npos)
  {
    return text;
  }
  std::string out = "\"";
  for (char c : text)
  {
    out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  }
  return out + "\"";
}


bool writeVtp(vtkPolyData* data, const std::string& file)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->WriteToOutputStringOn();
  writer->SetDataModeToBinary();
  if (writer->Write() != 1)
  {
    return false;
  }
  const std::string text = writer->GetOutputString();
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.flush();
  return static_cast<bool>(out);
}

bool writePartsCsv(vtkPolyData* model, const std::string& file)
{
  std::ofstream out(file);
  vtkFieldData* fd = model->GetFieldData();
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(arrays::PartName));
  vtkDataArray* extent = fd->GetArray(arrays::PartOBBExtent);
  vtkDataArray* thickness = fd->GetArray(arrays::PartThickness);
  vtkDataArray* ratio = fd->GetArray(arrays::PartAreaRatio);
  vtkDataArray* shape = fd->GetArray(arrays::PartShapeClass);
  vtkDataArray* material = fd->GetArray(arrays::PartMaterial);
  const char* shapes[] = { "linear", "curvilinear", "planar", "other" };
  const char* materials[] = { "unknown", "wood", "metal" };
  out << "part,name,material,length,width,height,thickness,area_ratio,shape_class\n";
  const vtkIdType n = names ? names->GetNumberOfValues() : 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    const int s = static_cast<int>(shape->GetComponent(p, 0));
    const int m = static_cast<int>(material->GetComponent(p, 0));
    out << p << "," << csvQuote(names->GetValue(p)) << "," << materials[(m >= 0 && m <= 2) ? m : 0]
        << "," << extent->GetComponent(p, 0) << "," << extent->GetComponent(p, 1) << ","
        << extent->GetComponent(p, 2) << "," << thickness->GetComponent(p, 0) << ","
        << ratio->GetComponent(p, 0) << "," << shapes[(s >= 0 && s <= 3) ? s : 3] << "\n";
  }
  out.flush();
  return static_cast<bool>(out);
}

bool writeContactsCsv(vtkPolyData* model, const std::string& file)
{
  std::ofstream out(file);
  vtkFieldData* fd = model->GetFieldData();
  vtkDataArray* pair = fd->GetArray(arrays::ContactPair);
  vtkDataArray* point = fd->GetArray(arrays::ContactPoint);
  vtkDataArray* angle = fd->GetArray(arrays::ContactAngle);
  vtkDataArray* distance = fd->GetArray(arrays::ContactDistance);
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(arrays::PartName));
  auto* joints = vtkStringArray::SafeDownCast(fd->GetAbstractArray(arrays::JointType));
  vtkDataArray* before = fd->GetArray(arrays::ContactAngleBefore);
  vtkDataArray* feasibility = fd->GetArray(arrays::ContactAngleFeasibility);
  vtkDataArray* isNew = fd->GetArray(arrays::ContactIsNew);
  const bool angles = before && feasibility && isNew;
  out << "contact,part_a,part_b,name_a,name_b,x,y,z,distance,angle_degrees,joint_type";
  if (angles)
  {
    out << ",angle_before_degrees,feasibility,new";
  }
  out << "\n";
  auto number = [](double value)
  { return std::isnan(value) ? std::string("N/A") : std::to_string(value); };
  const vtkIdType e = pair ? pair->GetNumberOfTuples() : 0;
  for (vtkIdType c = 0; c < e; ++c)
  {
    const auto a = static_cast<vtkIdType>(pair->GetComponent(c, 0));
    const auto b = static_cast<vtkIdType>(pair->GetComponent(c, 1));
    const double value = angle->GetComponent(c, 0);
    out << c << "," << a << "," << b << "," << csvQuote(names->GetValue(a)) << ","
        << csvQuote(names->GetValue(b)) << "," << point->GetComponent(c, 0) << ","
        << point->GetComponent(c, 1) << "," << point->GetComponent(c, 2) << ","
        << distance->GetComponent(c, 0) << ","
        << (std::isnan(value) ? std::string("N/A") : std::to_string(value)) << ","
        << (joints && c < joints->GetNumberOfValues() ? joints->GetValue(c) : std::string());
    if (angles)
    {
      out << "," << number(before->GetComponent(c, 0)) << ","
          << number(feasibility->GetComponent(c, 0)) << ","
          << (isNew->GetComponent(c, 0) != 0 ? 1 : 0);
    }
    out << "\n";
  }
  out.flush();
  return static_cast<bool>(out);
}

std::string snakeCase(const std::string& name)
{
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i)
  {
    const char c = name[i];
    if (std::isupper(static_cast<unsigned char>(c)))
    {
      if (i > 0)
      {
        out += '_';
      }
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    else
    {
      out += c;
    }
  }
  return out;
}

bool writeTableCsv(vtkTable* table, const std::string& file)
{
  std::ofstream out(file);
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    out << (c ? "," : "") << snakeCase(table->GetColumnName(c));
  }
  out << "\n";
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      const vtkVariant value = table->GetValue(r, c);
      std::string text;
      if (value.IsString())
      {
        text = csvQuote(value.ToString());
      }
      else if (value.IsDouble() || value.IsFloat())
      {
        const double x = value.ToDouble();
        text = std::isnan(x) ? std::string("N/A") : std::to_string(x);
      }
      else
      {
        text = value.ToString();
      }
      out << (c ? "," : "") << text;
    }
    out << "\n";
  }
  out.flush();
  return static_cast<bool>(out);
}

} // namespace mesh2fab
