// SPDX-License-Identifier: GPL-3.0-or-later
// The python_filters plugin: filters written in Python (VTKPythonAlgorithmBase subclasses with
// a declared property schema) found as *.py on the plugin search path, registered in the
// FilterRegistry like C++ filters. Python runs embedded through VTK's own
// vtkPythonInterpreter (the ParaView way); the app stays free of libpython unless this plugin
// is loaded.
//
// A script that starts with a metadata block (comment lines "# parallax-filter: {JSON}", see
// docs/plugins/authoring.md) is listed from that block alone: Python starts, and the script
// runs, only when one of its filters is first used. Scripts without the block are run when
// the plugin loads and declare their filters with a parallax_filter dict on the class.
// Exceptions inside the filter's methods (RequestData, ...) become the filter's error,
// "SCRIPT:LINE: Type: message", instead of VTK's generic failure.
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
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <dlfcn.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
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

std::string stringItem(const QJsonObject& o, const char* key, const std::string& fallback = "")
{
  const QJsonValue v = o.value(QLatin1String(key));
  if (v.isUndefined() || v.isNull())
  {
    return fallback;
  }
  if (!v.isString())
  {
    throw std::runtime_error(std::string("'") + key + "' must be a string");
  }
  return v.toString().toStdString();
}

void numberItem(const QJsonObject& o, const char* key, double& out)
{
  const QJsonValue v = o.value(QLatin1String(key));
  if (v.isUndefined() || v.isNull())
  {
    return;
  }
  if (!v.isDouble())
  {
    throw std::runtime_error(std::string("'") + key + "' must be a number");
  }
  out = v.toDouble();
}

/**
 * A filter declaration (the metadata block's JSON, or a class's parallax_filter dict turned
 * into JSON) as a FilterEntry without the factory.
 */
parallax::FilterEntry declaration(const QJsonObject& decl)
{
  parallax::FilterEntry entry;
  entry.Name = stringItem(decl, "name");
  if (entry.Name.empty())
  {
    throw std::runtime_error("parallax_filter needs a 'name'");
  }
  entry.Label = stringItem(decl, "label", entry.Name);
  entry.Help = stringItem(decl, "help", stringItem(decl, "description"));
  const QJsonValue props = decl.value(QLatin1String("properties"));
  if (!props.isUndefined() && !props.isArray())
  {
    throw std::runtime_error("'properties' must be a list of dicts");
  }
  const QJsonArray list = props.toArray();
  for (int i = 0; i < list.size(); ++i)
  {
    if (!list[i].isObject())
    {
      throw std::runtime_error("property " + std::to_string(i) + " must be a dict");
    }
    const QJsonObject p = list[i].toObject();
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
      const QJsonValue def = p.value(QLatin1String("default"));
      if (fp.Kind == T::Choice || fp.Kind == T::Text)
      {
        fp.DefaultText = stringItem(p, "default");
        for (const QJsonValue c : p.value(QLatin1String("choices")).toArray())
        {
          fp.Choices.push_back(c.isString() ? c.toString().toStdString()
                                            : QString::number(c.toDouble()).toStdString());
        }
        if (fp.Kind == T::Choice && fp.Choices.empty())
        {
          throw std::runtime_error("a choice needs a list of 'choices'");
        }
      }
      else if (fp.Kind == T::Vector3)
      {
        const QJsonArray v = def.toArray();
        if (!def.isArray() || v.size() != 3 || !v[0].isDouble() || !v[1].isDouble() ||
            !v[2].isDouble())
        {
          throw std::runtime_error("a vector3 needs a 'default' of three numbers");
        }
        fp.Default = { v[0].toDouble(), v[1].toDouble(), v[2].toDouble() };
      }
      else if (fp.Kind == T::Boolean)
      {
        if (!def.isUndefined() && !def.isBool())
        {
          throw std::runtime_error("a boolean's 'default' must be True or False");
        }
        fp.Default = { def.toBool() ? 1.0 : 0.0 };
      }
      else
      {
        if (!def.isUndefined() && !def.isDouble())
        {
          throw std::runtime_error("'default' has the wrong type");
        }
        fp.Default = { def.toDouble() };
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

/** A class's parallax_filter (a dict) as JSON, through Python's json module. */
QJsonObject declarationJson(PyObject* decl)
{
  if (!PyDict_Check(decl))
  {
    throw std::runtime_error("parallax_filter must be a dict");
  }
  Ref json(PyImport_ImportModule("json"));
  Ref dumped(json ? PyObject_CallMethod(json.P, "dumps", "O", decl) : nullptr);
  const char* text = dumped ? PyUnicode_AsUTF8(dumped.P) : nullptr;
  if (!text)
  {
    PyErr_Clear();
    throw std::runtime_error("parallax_filter must hold only strings, numbers, lists and dicts");
  }
  return QJsonDocument::fromJson(QByteArray(text)).object();
}

/**
 * The metadata block at the top of a script: after an optional shebang, SPDX or other
 * comment lines, a comment line "# parallax-filter: " followed by a JSON object (or a list of
 * them) that may go on over the following comment lines; it ends where its brackets close
 * (later comment lines are prose), at the latest at the first line that is not a comment or
 * is blank. No block: false. A block that is not valid JSON throws
 * "SCRIPT:LINE: metadata block: reason".
 */
bool readMetadataBlock(const std::string& path, std::vector<QJsonObject>& filters, int& blockLine)
{
  std::ifstream in(path);
  std::string line, json;
  int number = 0;
  blockLine = 0;
  // Brackets open outside JSON strings: the block ends where they close again.
  int depth = 0;
  bool inString = false, escaped = false, opened = false;
  auto scan = [&](const std::string& text)
  {
    for (char c : text)
    {
      if (opened && depth == 0)
      {
        return;
      }
      json += c;
      if (inString)
      {
        if (escaped)
        {
          escaped = false;
        }
        else if (c == '\\')
        {
          escaped = true;
        }
        else if (c == '"')
        {
          inString = false;
        }
        continue;
      }
      if (c == '"')
      {
        inString = true;
      }
      else if (c == '{' || c == '[')
      {
        ++depth;
        opened = true;
      }
      else if (c == '}' || c == ']')
      {
        --depth;
      }
    }
    json += '\n';
  };
  while (std::getline(in, line) && !(opened && depth <= 0))
  {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos)
    {
      if (blockLine)
      {
        break;
      }
      continue;
    }
    if (line[first] != '#')
    {
      break;
    }
    std::string comment = line.substr(first + 1);
    if (!blockLine)
    {
      const std::string marker = "parallax-filter:";
      const auto at = comment.find_first_not_of(' ');
      if (at != std::string::npos && comment.compare(at, marker.size(), marker) == 0)
      {
        blockLine = number;
        scan(comment.substr(at + marker.size()));
      }
      continue;
    }
    scan(comment);
  }
  if (!blockLine)
  {
    return false;
  }
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json), &error);
  const std::string where = path + ":" + std::to_string(blockLine) + ": metadata block: ";
  if (error.error != QJsonParseError::NoError)
  {
    throw std::runtime_error(where + error.errorString().toStdString() + " (at character " +
                             std::to_string(error.offset) + " of the JSON)");
  }
  if (doc.isObject())
  {
    filters.push_back(doc.object());
  }
  else
  {
    for (const QJsonValue v : doc.array())
    {
      if (!v.isObject())
      {
        throw std::runtime_error(where + "must be a JSON object or a list of objects");
      }
      filters.push_back(v.toObject());
    }
  }
  if (filters.empty())
  {
    throw std::runtime_error(where + "declares no filter");
  }
  return true;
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

/**
 * Wraps a filter class's pipeline methods once (RequestDataObject, RequestInformation,
 * RequestUpdateExtent, RequestData): an exception becomes the algorithm's ErrorEvent,
 * "SCRIPT:LINE: Type: message (in RequestData)" at the innermost line of the script, and the
 * method returns 0, so the filter fails with that text instead of VTK's generic error.
 */
const char* guardSource = R"py(
import functools
import traceback
from vtkmodules.vtkCommonCore import vtkCommand


def guard(cls, path):
    if cls.__dict__.get("_parallax_guarded"):
        return
    for name in ("RequestDataObject", "RequestInformation", "RequestUpdateExtent",
                 "RequestData"):
        method = getattr(cls, name, None)
        if method is None:
            continue

        def make(method, name):
            @functools.wraps(method)
            def guarded(self, *args):
                try:
                    return method(self, *args)
                except Exception as e:
                    frames = traceback.extract_tb(e.__traceback__)
                    mine = [f for f in frames if f.filename == path] or frames
                    where = "%s:%d" % (mine[-1].filename, mine[-1].lineno) if mine else path
                    self.InvokeEvent(vtkCommand.ErrorEvent, "%s: %s: %s (in %s)" % (
                        where, type(e).__name__, e, name))
                    return 0
            return guarded
        setattr(cls, name, make(method, name))
    cls._parallax_guarded = True
)py";

/** What every filter needs from Python, made once (Python started on first use). */
struct PythonRuntime
{
  PyObject* Base = nullptr;  // VTKPythonAlgorithmBase
  PyObject* Guard = nullptr; // guard(cls, path)
};

PythonRuntime& runtime()
{
  static PythonRuntime rt;
  if (rt.Base)
  {
    return rt;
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
  Ref module(PyModule_New("parallax_python_filters_guard"));
  PyObject* globals = PyModule_GetDict(module.P);
  PyDict_SetItemString(globals, "__builtins__", PyEval_GetBuiltins());
  Ref ran(PyRun_String(guardSource, Py_file_input, globals, globals));
  PyObject* guard = ran ? PyDict_GetItemString(globals, "guard") : nullptr;
  if (!guard)
  {
    throw std::runtime_error("the exception guard does not compile: " + pythonError("guard"));
  }
  // Both live as long as the process.
  Py_INCREF(guard);
  rt.Guard = guard;
  rt.Base = base.P;
  base.P = nullptr;
  Py_INCREF(module.P);
  return rt;
}

/** One script file, run at most once (its module kept for the process). */
struct Script
{
  std::string Path;
  std::string ModuleName;
  bool Ran = false;
  std::string Failure;         // why running it failed, rethrown at each use
  PyObject* Globals = nullptr; // borrowed from Module
  PyObject* Module = nullptr;
};

std::shared_ptr<Script> script(const std::string& path)
{
  static std::map<std::string, std::shared_ptr<Script>> scripts;
  auto& s = scripts[path];
  if (!s)
  {
    s = std::make_shared<Script>();
    s->Path = path;
    s->ModuleName =
      "parallax_plugin_" + QFileInfo(QString::fromStdString(path)).completeBaseName().toStdString();
  }
  return s;
}

/** Run the script once (Python started, GIL held); false with s.Failure set. */
bool run(Script& s)
{
  if (s.Ran)
  {
    return s.Failure.empty();
  }
  s.Ran = true;
  std::ifstream in(s.Path, std::ios::binary);
  if (!in)
  {
    s.Failure = s.Path + ": cannot read the script";
    return false;
  }
  std::stringstream source;
  source << in.rdbuf();
  s.Module = PyModule_New(s.ModuleName.c_str()); // kept: its classes make the filters
  s.Globals = PyModule_GetDict(s.Module);
  PyDict_SetItemString(s.Globals, "__builtins__", PyEval_GetBuiltins());
  Ref file(PyUnicode_FromString(s.Path.c_str()));
  PyDict_SetItemString(s.Globals, "__file__", file.P);
  Ref code(Py_CompileString(source.str().c_str(), s.Path.c_str(), Py_file_input));
  if (!code)
  {
    s.Failure = pythonError(s.Path);
    return false;
  }
  Ref result(PyEval_EvalCode(code.P, s.Globals, s.Globals));
  if (!result)
  {
    s.Failure = pythonError(s.Path);
    return false;
  }
  return true;
}

/** The filter classes the script defines itself (not imported ones), by name. */
std::vector<std::pair<std::string, PyObject*>> filterClasses(const Script& s, PyObject* base)
{
  std::vector<std::pair<std::string, PyObject*>> classes;
  PyObject *key = nullptr, *value = nullptr;
  Py_ssize_t pos = 0;
  while (PyDict_Next(s.Globals, &pos, &key, &value))
  {
    if (!PyType_Check(value) || value == base || PyObject_IsSubclass(value, base) != 1)
    {
      PyErr_Clear();
      continue;
    }
    Ref module(PyObject_GetAttrString(value, "__module__"));
    PyErr_Clear();
    if (text(module.P) == s.ModuleName)
    {
      classes.emplace_back(text(key), value);
    }
  }
  return classes;
}

/**
 * The class of filter `name`: `className` when given (a metadata block's "class"), else the
 * one whose parallax_filter names it, else the script's only filter class. Throws naming the
 * script.
 */
PyObject* filterClass(const Script& s,
  PyObject* base,
  const std::string& className,
  const std::string& name)
{
  if (!className.empty())
  {
    PyObject* cls = PyDict_GetItemString(s.Globals, className.c_str()); // borrowed
    if (!cls)
    {
      throw std::runtime_error(s.Path + ": class '" + className +
                               "' (named by the metadata block of filter '" + name +
                               "') is not defined");
    }
    if (!PyType_Check(cls) || PyObject_IsSubclass(cls, base) != 1)
    {
      PyErr_Clear();
      throw std::runtime_error(
        s.Path + ": " + className + " is no VTKPythonAlgorithmBase subclass");
    }
    return cls;
  }
  const auto classes = filterClasses(s, base);
  for (const auto& [n, cls] : classes)
  {
    Ref decl(PyObject_GetAttrString(cls, "parallax_filter"));
    PyErr_Clear();
    if (decl && PyDict_Check(decl.P))
    {
      PyObject* declared = PyDict_GetItemString(decl.P, "name");
      if (declared && text(declared) == name)
      {
        return cls;
      }
    }
  }
  if (classes.size() == 1)
  {
    return classes.front().second;
  }
  throw std::runtime_error(s.Path + ": the metadata block of filter '" + name +
                           "' names no \"class\" and the script defines " +
                           std::to_string(classes.size()) + " VTKPythonAlgorithmBase subclasses");
}

/** The factory of a Python filter: runs the script on first use (starting Python). */
std::function<vtkSmartPointer<vtkAlgorithm>(const parallax::FilterParameters&)> factory(
  std::shared_ptr<Script> s,
  std::string className,
  const parallax::FilterEntry& entry)
{
  const std::vector<parallax::FilterProperty> properties = entry.Properties;
  const std::string name = entry.Name;
  return [s, className, properties, name](const parallax::FilterParameters& parameters)
  {
    PythonRuntime& rt = runtime();
    Gil gil;
    if (!run(*s))
    {
      throw std::runtime_error(s->Failure);
    }
    PyObject* cls = filterClass(*s, rt.Base, className, name);
    Ref guarded(PyObject_CallFunction(rt.Guard, "Os", cls, s->Path.c_str()));
    if (!guarded)
    {
      throw std::runtime_error(pythonError(s->Path));
    }
    Ref object(PyObject_CallObject(cls, nullptr));
    if (!object)
    {
      throw std::runtime_error(pythonError(s->Path));
    }
    for (const auto& p : properties)
    {
      Ref v(parameterValue(p, parameters));
      if (!v || PyObject_SetAttrString(object.P, p.Name.c_str(), v.P) != 0)
      {
        throw std::runtime_error(pythonError(s->Path));
      }
    }
    vtkObjectBase* base = vtkPythonUtil::GetPointerFromObject(object.P, "vtkAlgorithm");
    if (!base)
    {
      PyErr_Clear();
      throw std::runtime_error(s->Path + ": " + name + " did not make a vtkAlgorithm");
    }
    // VTKPythonAlgorithmBase keeps its Python object alive while the algorithm lives.
    return vtkSmartPointer<vtkAlgorithm>(vtkAlgorithm::SafeDownCast(base));
  };
}

/** A script with a metadata block: its filters registered without running Python. */
void listScript(const std::string& path,
  const std::vector<QJsonObject>& filters,
  int blockLine,
  parallax::PluginRegistrar& registrar)
{
  const auto s = script(path);
  for (const QJsonObject& decl : filters)
  {
    parallax::FilterEntry entry;
    std::string className;
    try
    {
      entry = declaration(decl);
      className = stringItem(decl, "class");
    }
    catch (const std::exception& e)
    {
      registrar.reportProblem(
        path + ":" + std::to_string(blockLine) + ": metadata block: " + e.what());
      continue;
    }
    entry.Create = factory(s, className, entry);
    registrar.addFilter(entry);
  }
}

/** A script without a metadata block: run now; its classes' parallax_filter dicts. */
void loadScript(const std::string& path, parallax::PluginRegistrar& registrar)
{
  PythonRuntime& rt = runtime();
  Gil gil;
  const auto s = script(path);
  if (!run(*s))
  {
    registrar.reportProblem(s->Failure);
    return;
  }
  int found = 0;
  for (const auto& [className, cls] : filterClasses(*s, rt.Base))
  {
    if (!PyObject_HasAttrString(cls, "parallax_filter"))
    {
      continue;
    }
    Ref decl(PyObject_GetAttrString(cls, "parallax_filter"));
    parallax::FilterEntry entry;
    try
    {
      entry = declaration(declarationJson(decl.P));
    }
    catch (const std::exception& e)
    {
      PyErr_Clear();
      registrar.reportProblem(path + ": class " + className + ": " + e.what());
      continue;
    }
    entry.Create = factory(s, className, entry);
    registrar.addFilter(entry);
    ++found;
  }
  // A class that declares a filter but is no VTKPythonAlgorithmBase subclass.
  PyObject *key = nullptr, *value = nullptr;
  Py_ssize_t pos = 0;
  while (PyDict_Next(s->Globals, &pos, &key, &value))
  {
    if (PyType_Check(value) && PyObject_HasAttrString(value, "parallax_filter") &&
        PyObject_IsSubclass(value, rt.Base) != 1)
    {
      registrar.reportProblem(
        path + ": class " + text(key) +
        " declares parallax_filter but is no VTKPythonAlgorithmBase subclass");
    }
    PyErr_Clear();
  }
  if (found == 0)
  {
    registrar.reportProblem(
      path + ": no filter found (a metadata block, or a VTKPythonAlgorithmBase subclass with a "
             "parallax_filter dict)");
  }
}
} // namespace

void parallaxRegisterPlugin_python_filters(parallax::PluginRegistrar& registrar)
{
  std::set<std::string> seen;
  for (const std::string& folder : registrar.searchPaths())
  {
    const QDir dir(QString::fromStdString(folder));
    for (const QFileInfo& f :
      dir.entryInfoList({ QStringLiteral("*.py") }, QDir::Files | QDir::Readable, QDir::Name))
    {
      const std::string path = f.canonicalFilePath().toStdString();
      if (!seen.insert(path).second)
      {
        continue;
      }
      std::vector<QJsonObject> filters;
      int blockLine = 0;
      bool described = false;
      try
      {
        described = readMetadataBlock(path, filters, blockLine);
      }
      catch (const std::exception& e)
      {
        registrar.reportProblem(e.what());
        continue;
      }
      if (described)
      {
        listScript(path, filters, blockLine, registrar); // Python is not started
      }
      else
      {
        loadScript(path, registrar); // starts Python (throws when it cannot)
      }
    }
  }
}
