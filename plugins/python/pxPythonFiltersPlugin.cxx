// SPDX-License-Identifier: GPL-3.0-or-later
// The python_filters plugin: filters written in Python (VTKPythonAlgorithmBase subclasses with
// a declared property schema) found as *.py on the plugin search path, registered in the
// FilterRegistry like C++ filters. Python runs embedded through VTK's own
// vtkPythonInterpreter (the ParaView way); the app stays free of libpython unless this plugin
// is loaded, and Python starts only when a script is on the search path.
// Python.h first (through vtkPython.h), as Python requires, and before Qt's "slots" macro.
#include <vtkPython.h>

#include "pxFilterRegistry.h"
#include "pxPluginApi.h"

#include <vtkAlgorithm.h>
#include <vtkPythonInterpreter.h>
#include <vtkPythonUtil.h>
#include <vtkSmartPointer.h>

#include <QDir>
#include <QFileInfo>

#include <dlfcn.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
/** Holds the GIL for a scope (recursive: fine where the thread holds it already). */
class Gil
{
public:
  Gil()
    : State(PyGILState_Ensure())
  {
  }
  ~Gil() { PyGILState_Release(this->State); }
  Gil(const Gil&) = delete;
  Gil& operator=(const Gil&) = delete;

private:
  PyGILState_STATE State;
};

/** A new reference, released at the end of the scope. */
struct Ref
{
  PyObject* P = nullptr;
  explicit Ref(PyObject* p = nullptr)
    : P(p)
  {
  }
  ~Ref() { Py_XDECREF(this->P); }
  Ref(const Ref&) = delete;
  Ref& operator=(const Ref&) = delete;
  explicit operator bool() const { return this->P != nullptr; }
};

std::string text(PyObject* o)
{
  if (!o)
  {
    return "";
  }
  Ref s(PyObject_Str(o));
  const char* c = s ? PyUnicode_AsUTF8(s.P) : nullptr;
  if (!c)
  {
    PyErr_Clear();
    return "?";
  }
  return c;
}

/**
 * The pending Python exception as "FILE:LINE: Type: message" (the innermost frame in file,
 * or the SyntaxError's own line); clears it.
 */
std::string pythonError(const std::string& file)
{
  PyObject *type = nullptr, *value = nullptr, *trace = nullptr;
  PyErr_Fetch(&type, &value, &trace);
  PyErr_NormalizeException(&type, &value, &trace);
  Ref t(type), v(value), tb(trace);
  std::string name = type ? (reinterpret_cast<PyTypeObject*>(type)->tp_name) : "error";
  long line = -1;
  std::string where = file;
  if (type && PyErr_GivenExceptionMatches(type, PyExc_SyntaxError) && value)
  {
    Ref lineno(PyObject_GetAttrString(value, "lineno"));
    if (lineno && PyLong_Check(lineno.P))
    {
      line = PyLong_AsLong(lineno.P);
    }
    Ref msg(PyObject_GetAttrString(value, "msg"));
    PyErr_Clear();
    std::ostringstream out;
    out << where << (line > 0 ? ":" + std::to_string(line) : "") << ": " << name << ": "
        << (msg ? text(msg.P) : text(value));
    return out.str();
  }
  // The last traceback entry in this file (else the last one).
  for (PyObject* entry = trace; entry;
       entry = reinterpret_cast<PyObject*>(reinterpret_cast<PyTracebackObject*>(entry)->tb_next))
  {
    auto* e = reinterpret_cast<PyTracebackObject*>(entry);
    PyCodeObject* code = PyFrame_GetCode(e->tb_frame);
    const std::string entryFile = code ? text(code->co_filename) : "";
    Py_XDECREF(code);
    if (entryFile == file || line < 0)
    {
      // The attribute, not the field: Python 3.11 computes tb_lineno lazily.
      Ref lineno(PyObject_GetAttrString(entry, "tb_lineno"));
      line = lineno && PyLong_Check(lineno.P) ? PyLong_AsLong(lineno.P) : -1;
      PyErr_Clear();
      where = entryFile.empty() ? file : entryFile;
    }
  }
  std::ostringstream out;
  out << where << (line > 0 ? ":" + std::to_string(line) : "") << ": " << name << ": "
      << text(value);
  return out.str();
}

/** Make libpython's symbols global: VTK's Python extension modules expect them there. */
void exportPythonSymbols()
{
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&Py_IsInitialized), &info) && info.dli_fname)
  {
    (void)dlopen(info.dli_fname, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD);
  }
}

bool startPython()
{
  if (Py_IsInitialized())
  {
    return true;
  }
  exportPythonSymbols();
  vtkPythonInterpreter::SetRedirectOutput(false); // print() goes to stdout, not VTK's log
  return vtkPythonInterpreter::Initialize(0);
}

parallax::FilterProperty::Type propertyType(const std::string& name)
{
  using T = parallax::FilterProperty::Type;
  static const std::pair<const char*, T> types[] = { { "number", T::Number },
    { "integer", T::Integer },
    { "boolean", T::Boolean },
    { "vector3", T::Vector3 },
    { "choice", T::Choice },
    { "text", T::Text } };
  for (const auto& [n, t] : types)
  {
    if (name == n)
    {
      return t;
    }
  }
  throw std::runtime_error(
    "unknown type '" + name + "' (number, integer, boolean, vector3, choice, text)");
}

std::string stringItem(PyObject* dict, const char* key, const std::string& fallback = "")
{
  PyObject* v = PyDict_GetItemString(dict, key); // borrowed
  if (!v)
  {
    return fallback;
  }
  if (!PyUnicode_Check(v))
  {
    throw std::runtime_error(std::string("'") + key + "' must be a string");
  }
  return PyUnicode_AsUTF8(v);
}

bool numberItem(PyObject* dict, const char* key, double& out)
{
  PyObject* v = PyDict_GetItemString(dict, key);
  if (!v)
  {
    return false;
  }
  if (!PyNumber_Check(v) || PyUnicode_Check(v))
  {
    throw std::runtime_error(std::string("'") + key + "' must be a number");
  }
  out = PyFloat_AsDouble(v);
  if (PyErr_Occurred())
  {
    PyErr_Clear();
    throw std::runtime_error(std::string("'") + key + "' must be a number");
  }
  return true;
}

/** parallax_filter = {...} of a class, as a FilterEntry (without the factory). */
parallax::FilterEntry declaration(PyObject* decl)
{
  if (!PyDict_Check(decl))
  {
    throw std::runtime_error("parallax_filter must be a dict");
  }
  parallax::FilterEntry entry;
  entry.Name = stringItem(decl, "name");
  if (entry.Name.empty())
  {
    throw std::runtime_error("parallax_filter needs a 'name'");
  }
  entry.Label = stringItem(decl, "label", entry.Name);
  entry.Help = stringItem(decl, "help");
  PyObject* props = PyDict_GetItemString(decl, "properties");
  if (props && !PyList_Check(props))
  {
    throw std::runtime_error("'properties' must be a list of dicts");
  }
  for (Py_ssize_t i = 0; props && i < PyList_Size(props); ++i)
  {
    PyObject* p = PyList_GetItem(props, i);
    if (!PyDict_Check(p))
    {
      throw std::runtime_error("property " + std::to_string(i) + " must be a dict");
    }
    parallax::FilterProperty fp;
    fp.Name = stringItem(p, "name");
    if (fp.Name.empty())
    {
      throw std::runtime_error("property " + std::to_string(i) + " needs a 'name'");
    }
    try
    {
      fp.Label = stringItem(p, "label", fp.Name);
      fp.Help = stringItem(p, "help");
      fp.Kind = propertyType(stringItem(p, "type", "number"));
      numberItem(p, "min", fp.Minimum);
      numberItem(p, "max", fp.Maximum);
      using T = parallax::FilterProperty::Type;
      PyObject* def = PyDict_GetItemString(p, "default");
      if (fp.Kind == T::Choice || fp.Kind == T::Text)
      {
        fp.DefaultText = stringItem(p, "default");
        PyObject* choices = PyDict_GetItemString(p, "choices");
        for (Py_ssize_t k = 0; choices && PyList_Check(choices) && k < PyList_Size(choices); ++k)
        {
          fp.Choices.push_back(text(PyList_GetItem(choices, k)));
        }
        if (fp.Kind == T::Choice && fp.Choices.empty())
        {
          throw std::runtime_error("a choice needs a list of 'choices'");
        }
      }
      else if (fp.Kind == T::Vector3)
      {
        if (!def || !PySequence_Check(def) || PySequence_Size(def) != 3)
        {
          throw std::runtime_error("a vector3 needs a 'default' of three numbers");
        }
        for (Py_ssize_t k = 0; k < 3; ++k)
        {
          Ref item(PySequence_GetItem(def, k));
          fp.Default.push_back(PyFloat_AsDouble(item.P));
        }
      }
      else
      {
        double d = 0.0;
        if (def && (fp.Kind == T::Boolean ? PyBool_Check(def) : true))
        {
          d = PyFloat_AsDouble(def);
        }
        else if (def)
        {
          throw std::runtime_error("a boolean's 'default' must be True or False");
        }
        fp.Default = { d };
      }
      if (PyErr_Occurred())
      {
        PyErr_Clear();
        throw std::runtime_error("'default' has the wrong type");
      }
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error("property '" + fp.Name + "': " + e.what());
    }
    entry.Properties.push_back(fp);
  }
  return entry;
}

/** The Python value of one parameter, a new reference. */
PyObject* parameterValue(const parallax::FilterProperty& p, const parallax::FilterParameters& v)
{
  using T = parallax::FilterProperty::Type;
  switch (p.Kind)
  {
    case T::Integer:
      return PyLong_FromLongLong(static_cast<long long>(std::llround(v.number(p.Name))));
    case T::Boolean:
      return PyBool_FromLong(v.number(p.Name) != 0.0);
    case T::Vector3:
    {
      const std::vector<double> n = v.numbers(p.Name);
      return Py_BuildValue("(ddd)", n.at(0), n.at(1), n.at(2));
    }
    case T::Choice:
    case T::Text:
      return PyUnicode_FromString(v.string(p.Name).c_str());
    case T::Number:
      break;
  }
  return PyFloat_FromDouble(v.number(p.Name));
}

/** Run one script; its filter classes into registrar, its problems reported. */
void loadScript(const std::string& path, PyObject* baseClass, parallax::PluginRegistrar& registrar)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream source;
  source << in.rdbuf();
  const std::string moduleName =
    "parallax_plugin_" + QFileInfo(QString::fromStdString(path)).completeBaseName().toStdString();
  Ref module(PyModule_New(moduleName.c_str()));
  PyObject* globals = PyModule_GetDict(module.P); // borrowed
  PyDict_SetItemString(globals, "__builtins__", PyEval_GetBuiltins());
  Ref file(PyUnicode_FromString(path.c_str()));
  PyDict_SetItemString(globals, "__file__", file.P);
  Ref code(Py_CompileString(source.str().c_str(), path.c_str(), Py_file_input));
  if (!code)
  {
    registrar.reportProblem(pythonError(path));
    return;
  }
  Ref result(PyEval_EvalCode(code.P, globals, globals));
  if (!result)
  {
    registrar.reportProblem(pythonError(path));
    return;
  }
  int found = 0;
  PyObject *key = nullptr, *value = nullptr;
  Py_ssize_t pos = 0;
  while (PyDict_Next(globals, &pos, &key, &value))
  {
    if (!PyType_Check(value) || value == baseClass ||
        !PyObject_HasAttrString(value, "parallax_filter"))
    {
      continue;
    }
    const std::string className = text(key);
    if (PyObject_IsSubclass(value, baseClass) != 1)
    {
      PyErr_Clear();
      registrar.reportProblem(
        path + ": class " + className +
        " declares parallax_filter but is no VTKPythonAlgorithmBase subclass");
      continue;
    }
    Ref decl(PyObject_GetAttrString(value, "parallax_filter"));
    parallax::FilterEntry entry;
    try
    {
      entry = declaration(decl.P);
    }
    catch (const std::exception& e)
    {
      PyErr_Clear();
      registrar.reportProblem(path + ": class " + className + ": " + e.what());
      continue;
    }
    Py_INCREF(value); // the class lives as long as the registry (the process)
    PyObject* cls = value;
    const std::vector<parallax::FilterProperty> properties = entry.Properties;
    const std::string where = path + ": " + className;
    entry.Create = [cls, properties, where, path](const parallax::FilterParameters& parameters)
    {
      Gil gil;
      Ref object(PyObject_CallObject(cls, nullptr));
      if (!object)
      {
        throw std::runtime_error(pythonError(path));
      }
      for (const auto& p : properties)
      {
        Ref v(parameterValue(p, parameters));
        if (!v || PyObject_SetAttrString(object.P, p.Name.c_str(), v.P) != 0)
        {
          throw std::runtime_error(pythonError(path));
        }
      }
      vtkObjectBase* base = vtkPythonUtil::GetPointerFromObject(object.P, "vtkAlgorithm");
      if (!base)
      {
        PyErr_Clear();
        throw std::runtime_error(where + " did not make a vtkAlgorithm");
      }
      // VTKPythonAlgorithmBase keeps its Python object alive while the algorithm lives.
      return vtkSmartPointer<vtkAlgorithm>(vtkAlgorithm::SafeDownCast(base));
    };
    registrar.addFilter(entry);
    ++found;
  }
  if (found == 0)
  {
    registrar.reportProblem(
      path + ": no filter found (a VTKPythonAlgorithmBase subclass with a parallax_filter dict)");
  }
}
} // namespace

void parallaxRegisterPlugin_python_filters(parallax::PluginRegistrar& registrar)
{
  std::vector<std::string> scripts;
  std::set<std::string> seen;
  for (const std::string& folder : registrar.searchPaths())
  {
    const QDir dir(QString::fromStdString(folder));
    for (const QFileInfo& f :
      dir.entryInfoList({ QStringLiteral("*.py") }, QDir::Files | QDir::Readable, QDir::Name))
    {
      const std::string path = f.canonicalFilePath().toStdString();
      if (seen.insert(path).second)
      {
        scripts.push_back(path);
      }
    }
  }
  if (scripts.empty())
  {
    return; // nothing to do: Python is not started
  }
  if (!startPython())
  {
    throw std::runtime_error("cannot start the embedded Python interpreter");
  }
  Gil gil;
  Ref util(PyImport_ImportModule("vtkmodules.util.vtkAlgorithm"));
  Ref base(util ? PyObject_GetAttrString(util.P, "VTKPythonAlgorithmBase") : nullptr);
  if (!base)
  {
    throw std::runtime_error(
      "Python cannot import VTKPythonAlgorithmBase (is python3-vtk9 installed?): " +
      pythonError("vtkmodules.util.vtkAlgorithm"));
  }
  for (const std::string& path : scripts)
  {
    loadScript(path, base.P, registrar);
  }
}
