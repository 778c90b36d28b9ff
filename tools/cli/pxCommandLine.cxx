// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCommandLine.h"

#include "pxAtomicFile.h"
#include "pxCliCommand.h"
#include "pxCliPlugins.h"
#include "pxDatasetInfo.h"
#include "pxDisplayConfiguration.h"
#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxHeadPose.h"
#include "pxHeadlessRenderer.h"
#include "pxLineChart.h"
#include "pxOffAxisProjection.h"
#include "pxPerception.h"
#include "pxProceduralSources.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"
#include "pxResources.h"
#include "pxScene.h"
#include "pxSceneChoices.h" // plugins/#9: the scene's render pass
#include "pxSceneFile.h"
#include "pxShadingOverrides.h"
#include "pxShadingSettings.h"
#include "pxSoftwareRenderer.h"
#include "pxViewerSetup.h"
#include "vtkPxOutputWindow.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <vtkDataObject.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>

#include <unistd.h>

namespace parallax
{
namespace
{
constexpr int ExitFailure = 1;
constexpr int ExitUsage = 2;

/** "1280x720" → width, height. */
bool parseSize(const std::string& text, int& w, int& h)
{
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || !in.eof())
  {
    return false;
  }
  return w > 0 && h > 0 && w <= 16384 && h <= 16384;
}

/** "1,2,3" → vector of 3. */
bool parseVec3(const std::string& text, Vec3& v)
{
  std::istringstream in(text);
  char c1 = 0, c2 = 0;
  if (!(in >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',' || !in.eof())
  {
    return false;
  }
  return true;
}

Scene loadInput(const std::string& input)
{
  if (SceneFile::isSceneFile(input))
  {
    return SceneFile::load(input);
  }
  if (!ReaderRegistry::instance().find(input) && std::filesystem::exists(input))
  {
    throw Error(input,
      "unsupported file type '" + ReaderRegistry::extensionOf(input) +
        "' (see 'parallax formats')");
  }
  return Scene::fromDataFile(input);
}

std::string describeScene(const Scene& scene, const std::string& path)
{
  std::ostringstream out;
  out << "File:       " << path << "\n";
  out << "Format:     Parallax scene (version " << SceneFile::FormatVersion << ")\n";
  out << "Name:       " << scene.Name << "\n";
  out << "Units:      " << lengthUnitSymbol(scene.Units) << "\n";
  out << "Nodes:      " << scene.size() << "\n";
  for (NodeId id : scene.depthFirst())
  {
    int depth = 0;
    for (NodeId p = scene.at(id).Parent; p != NoNode; p = scene.at(p).Parent)
    {
      ++depth;
    }
    const Node& n = scene.at(id);
    out << "  " << std::string(static_cast<std::size_t>(depth) * 2, ' ') << n.Name;
    if (n.Object.Type == ObjectSpec::Kind::File)
    {
      out << "  [file " << n.Object.File << "]";
    }
    else if (n.Object.Type == ObjectSpec::Kind::Source)
    {
      out << "  [" << n.Object.Source << "]";
    }
    else if (n.Object.Type == ObjectSpec::Kind::Filter)
    {
      out << "  [filter " << n.Object.describe() << "]";
    }
    if (!n.Visible)
    {
      out << "  (hidden)";
    }
    out << "\n";
  }
  return out.str();
}

nlohmann::json nodeJson(const Scene& scene, NodeId id)
{
  const Node& n = scene.at(id);
  nlohmann::json j = { { "name", n.Name }, { "visible", n.Visible } };
  if (n.Object.Type == ObjectSpec::Kind::File)
  {
    j["file"] = n.Object.File;
  }
  else if (n.Object.Type == ObjectSpec::Kind::Source)
  {
    j["source"] = n.Object.Source;
  }
  else if (n.Object.Type == ObjectSpec::Kind::Filter)
  {
    j["filter"] = n.Object.Filter;
    j["object"] = n.Object.describe();
  }
  if (!n.Children.empty())
  {
    j["children"] = nlohmann::json::array();
    for (NodeId c : n.Children)
    {
      j["children"].push_back(nodeJson(scene, c));
    }
  }
  return j;
}

std::string describeSceneJson(const Scene& scene, const std::string& path)
{
  nlohmann::json j = { { "file", path },
    { "format", "Parallax scene" },
    { "version", SceneFile::FormatVersion },
    { "name", scene.Name },
    { "units", lengthUnitSymbol(scene.Units) },
    { "node_count", scene.size() },
    { "nodes", nlohmann::json::array() } };
  for (NodeId id : scene.roots())
  {
    j["nodes"].push_back(nodeJson(scene, id));
  }
  return j.dump(2);
}

nlohmann::json matrixJson(const Transform& m)
{
  return m.rowMajor();
}

void printMatrix(std::ostream& out, const char* label, const Transform& m)
{
  out << "    " << label << ":\n";
  for (int r = 0; r < 4; ++r)
  {
    out << "      ";
    for (int c = 0; c < 4; ++c)
    {
      out << std::setw(14) << std::setprecision(8) << m(r, c);
    }
    out << "\n";
  }
}

int printProjection(const std::string& displayName,
  const std::string& headText,
  const std::string& eyeText,
  double ipd,
  double nearDistance,
  double farDistance,
  bool asJson,
  std::ostream& out,
  Reporter& reporter)
{
  const DisplayConfiguration display = DisplayConfiguration::find(displayName);
  const HeadPose head = HeadPose::parse(headText);
  std::vector<Eye> eyes{ Eye::Left, Eye::Right, Eye::Centre };
  if (!eyeText.empty())
  {
    Eye only;
    if (!parseEye(eyeText, only))
    {
      throw Error("--eye", "expected left, right or centre, got '" + eyeText + "'");
    }
    eyes = { only };
  }
  const double useIpd = ipd >= 0.0 ? ipd : display.Ipd;
  const double n = nearDistance > 0.0 ? nearDistance : display.Near;
  const double f = farDistance > 0.0 ? farDistance : display.Far;
  nlohmann::json root = { { "display", display.Name },
    { "ipd", useIpd },
    { "head",
      { { "position", head.Position },
        { "yaw", head.Yaw },
        { "pitch", head.Pitch },
        { "roll", head.Roll } } },
    { "screens", nlohmann::json::array() },
    { "skipped", nlohmann::json::array() } };
  if (!asJson)
  {
    out << "Display: " << display.Name << "  (ipd " << useIpd << " m, near " << n << " m, far " << f
        << " m)\n";
  }
  for (const Screen& screen : display.Screens)
  {
    nlohmann::json entry = { { "name", screen.Name }, { "eyes", nlohmann::json::object() } };
    std::string problem;
    std::ostringstream text;
    for (Eye eye : eyes)
    {
      try
      {
        const EyeProjection p = OffAxisProjection::kooima(screen, head.eye(eye, useIpd), n, f);
        const Frustum& fr = p.Extents;
        entry["eyes"][eyeName(eye)] = { { "view", matrixJson(p.View) },
          { "projection", matrixJson(p.Projection) },
          { "frustum",
            { { "l", fr.Left },
              { "r", fr.Right },
              { "b", fr.Bottom },
              { "t", fr.Top },
              { "n", fr.Near },
              { "f", fr.Far } } } };
        text << "  eye " << eyeName(eye) << " at (" << head.eye(eye, useIpd)[0] << ", "
             << head.eye(eye, useIpd)[1] << ", " << head.eye(eye, useIpd)[2] << ")\n";
        text << "    frustum: l " << fr.Left << "  r " << fr.Right << "  b " << fr.Bottom << "  t "
             << fr.Top << "  n " << fr.Near << "  f " << fr.Far << "\n";
        printMatrix(text, "view (room -> eye)", p.View);
        printMatrix(text, "projection (eye -> clip)", p.Projection);
      }
      catch (const Error& e)
      {
        problem = e.reason();
        break;
      }
    }
    if (!problem.empty())
    {
      reporter.warning("screen '" + screen.Name + "' skipped: " + problem);
      root["skipped"].push_back({ { "name", screen.Name }, { "reason", problem } });
      continue;
    }
    root["screens"].push_back(entry);
    if (!asJson)
    {
      out << "Screen " << screen.Name << "\n" << text.str();
    }
  }
  if (asJson)
  {
    out << root.dump(2) << "\n";
  }
  if (root["screens"].empty())
  {
    throw Error(displayName, "the head is behind every screen; nothing to project");
  }
  return 0;
}

int printPerception(const std::string& displayName,
  const std::string& trueText,
  const std::string& assumedText,
  const std::string& screenName,
  double behind,
  double front,
  int samples,
  const std::string& csvPath,
  const std::string& plotPath,
  std::ostream& out)
{
  const DisplayConfiguration display = DisplayConfiguration::find(displayName);
  const HeadPose trueHead = HeadPose::parse(trueText);
  const HeadPose assumedHead = HeadPose::parse(assumedText);
  const Screen* screen = &display.Screens.front();
  if (!screenName.empty())
  {
    screen = nullptr;
    for (const Screen& s : display.Screens)
    {
      if (s.Name == screenName)
      {
        screen = &s;
      }
    }
    if (!screen)
    {
      throw Error("--screen", "no screen '" + screenName + "' in " + display.Name);
    }
  }
  const double eyeDistance = screen->distance(assumedHead.Position);
  if (!(eyeDistance > 0.0) || !(screen->distance(trueHead.Position) > 0.0))
  {
    throw Error(screen->Name, "both heads must be in front of the screen");
  }
  if (front < 0.0)
  {
    front = 0.9 * eyeDistance;
  }
  if (front >= eyeDistance)
  {
    throw Error("--front", "must be less than the eye's distance from the screen");
  }
  const auto curve = Perception::curve(*screen,
    assumedHead.eye(Eye::Left, display.Ipd),
    assumedHead.eye(Eye::Right, display.Ipd),
    trueHead.eye(Eye::Left, display.Ipd),
    trueHead.eye(Eye::Right, display.Ipd),
    behind,
    front,
    samples);
  std::ostringstream csv;
  csv << "distance_m,intended_x,intended_y,intended_z,perceived_x,perceived_y,perceived_z,"
         "deviation_x_m,deviation_y_m,deviation_depth_m,ray_gap_m\n";
  csv << std::setprecision(10);
  for (const auto& c : curve)
  {
    csv << c.Distance << "," << c.Intended[0] << "," << c.Intended[1] << "," << c.Intended[2] << ","
        << c.Perceived[0] << "," << c.Perceived[1] << "," << c.Perceived[2] << "," << c.DeviationX
        << "," << c.DeviationY << "," << c.DeviationZ << "," << c.Gap << "\n";
  }
  if (!csvPath.empty())
  {
    writeTextAtomically(csvPath, csv.str());
  }
  if (!plotPath.empty())
  {
    LineChart chart;
    chart.Title =
      "Deviation of the perceived position (" + display.Name + ", " + screen->Name + ")";
    chart.XLabel = "distance of the point from the screen (m, + towards the viewer)";
    chart.YLabel = "deviation (m)";
    LineChart::Series dx{ "x (along the screen)", {} }, dz{ "depth (along the normal)", {} };
    for (const auto& c : curve)
    {
      chart.X.push_back(c.Distance);
      dx.Y.push_back(c.DeviationX);
      dz.Y.push_back(c.DeviationZ);
    }
    chart.Lines = { dx, dz };
    chart.writePng(plotPath);
  }
  if (csvPath.empty())
  {
    out << "Screen " << screen->Name << " of " << display.Name << "; deviations of the perceived "
        << "from the intended position, in metres:\n";
    out << std::setw(12) << "distance" << std::setw(14) << "dev_x" << std::setw(14) << "dev_y"
        << std::setw(14) << "dev_depth"
        << "\n";
    for (const auto& c : curve)
    {
      out << std::setw(12) << std::setprecision(4) << c.Distance << std::setw(14)
          << std::setprecision(6) << c.DeviationX << std::setw(14) << c.DeviationY << std::setw(14)
          << c.DeviationZ << "\n";
    }
  }
  return 0;
}

/**
 * The CLI's camera options for the software renderer: the view is set up exactly as for the
 * OpenGL path (a vtkRenderer needs no window for that), then handed over as a CameraSpec.
 */
CameraSpec cliCamera(const Scene& scene, const RenderOptions& o, Reporter& reporter)
{
  GeometryCache cache;
  vtkNew<vtkRenderer> renderer;
  SceneRenderer setup(renderer, cache, &reporter);
  setup.build(scene);
  setup.applySettings(scene);
  if (o.Preset)
  {
    setup.resetCamera(*o.Preset);
  }
  CameraSpec c = setup.currentCamera();
  if (o.Position)
  {
    c.Position = *o.Position;
  }
  if (o.FocalPoint)
  {
    c.FocalPoint = *o.FocalPoint;
  }
  if (o.ViewUp)
  {
    c.ViewUp = *o.ViewUp;
  }
  if (o.ViewAngle)
  {
    c.ViewAngle = *o.ViewAngle;
  }
  if (o.Zoom != 1.0)
  {
    c.ViewAngle = 2.0 * std::atan(std::tan(c.ViewAngle * M_PI / 360.0) / o.Zoom) * 180.0 / M_PI;
  }
  return c;
}

int renderSoftware(const Scene& scene,
  const RenderOptions& o,
  const std::string& shading,
  bool culling,
  int depthBits,
  int threads,
  const std::string& output,
  bool timing,
  std::ostream& err,
  Reporter& reporter)
{
  SoftwareRenderer renderer;
  std::vector<std::string> errors;
  const auto meshes = renderer.meshes(scene, &errors);
  if (!errors.empty() && o.Strict)
  {
    throw Error("", errors.front());
  }
  for (const auto& e : errors)
  {
    reporter.warning(e);
  }
  SoftwareCamera camera =
    SoftwareRenderer::camera(cliCamera(scene, o, reporter), meshes, o.Width, o.Height);
  const SoftwareCamera sceneLook = renderer.camera(scene, o.Width, o.Height);
  camera.Background = sceneLook.Background;
  camera.BackgroundTop = sceneLook.BackgroundTop;
  SoftwareOptions options;
  parseShadingModel(shading, options.Shading);
  options.BackfaceCulling = culling;
  options.DepthBits = depthBits;
  options.Threads = threads;
  ShadingSettings::fromScene(scene, "render").applyTo(options);
  const SoftwareFrame frame = SoftwareRenderer::render(meshes, camera, options);
  HeadlessRenderer::writePng(frame.Image, output);
  if (timing)
  {
    const auto& st = frame.Stats;
    err << "software-ms: " << st.TotalSeconds * 1000 << " (geometry " << st.GeometrySeconds * 1000
        << ", raster " << st.RasterSeconds * 1000 << ", threads " << st.Threads << ")\n";
    err << "triangles: " << st.TrianglesIn << " in, " << st.Culled << " culled ("
        << (st.TrianglesIn ? 100.0 * st.Culled / st.TrianglesIn : 0.0) << " %), " << st.Rejected
        << " rejected, " << st.Clipped << " clipped; " << st.PixelsWritten << " pixels written\n";
  }
  return 0;
}

/** Heat colour for a difference 0..255: black, red, yellow, white. */
void heat(int d, unsigned char* rgb)
{
  const double t = std::min(1.0, d / 96.0); // 96/255 and more is white
  rgb[0] = static_cast<unsigned char>(255 * std::min(1.0, 3 * t));
  rgb[1] = static_cast<unsigned char>(255 * std::clamp(3 * t - 1, 0.0, 1.0));
  rgb[2] = static_cast<unsigned char>(255 * std::clamp(3 * t - 2, 0.0, 1.0));
}

int compareShadings(const Scene& scene,
  int w,
  int h,
  int threads,
  const std::string& output,
  std::ostream& out)
{
  SoftwareRenderer renderer;
  std::vector<std::string> errors;
  const auto meshes = renderer.meshes(scene, &errors);
  if (!errors.empty())
  {
    throw Error("", errors.front());
  }
  const SoftwareCamera camera = renderer.camera(scene, w, h);
  const ShadingModel models[4] = {
    ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::Hybrid
  };
  std::vector<vtkSmartPointer<vtkImageData>> images;
  std::vector<double> ms;
  for (ShadingModel m : models)
  {
    SoftwareOptions options;
    options.Shading = m;
    options.Threads = threads;
    // The scene's shading section (materials, lights, planes) as in `render --software`.
    ShadingSettings::fromScene(scene, "compare").applyTo(options);
    const SoftwareFrame frame = SoftwareRenderer::render(meshes, camera, options);
    images.push_back(frame.Image);
    ms.push_back(frame.Stats.RasterSeconds * 1000);
  }
  // 4 x 2 grid: the shadings on top, below each its difference to Phong as a heat map.
  auto grid = vtkSmartPointer<vtkImageData>::New();
  grid->SetDimensions(4 * w, 2 * h, 1);
  grid->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(grid->GetScalarPointer());
  const auto* phong = static_cast<unsigned char*>(images[2]->GetScalarPointer());
  out << "panel      raster-ms  max-diff  mean-diff  pixels>16 (against phong)\n";
  for (int k = 0; k < 4; ++k)
  {
    const auto* src = static_cast<unsigned char*>(images[k]->GetScalarPointer());
    long long sum = 0, over = 0;
    int maxDiff = 0;
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3;
        // Image rows run bottom-up: row y of the panel goes to grid row h + y (top half).
        unsigned char* top = dst + ((static_cast<std::size_t>(h + y) * 4 * w) + k * w + x) * 3;
        unsigned char* bottom = dst + ((static_cast<std::size_t>(y) * 4 * w) + k * w + x) * 3;
        int d = 0;
        for (int c = 0; c < 3; ++c)
        {
          top[c] = src[i + c];
          d = std::max(d, std::abs(int(src[i + c]) - int(phong[i + c])));
        }
        heat(d, bottom);
        sum += d;
        over += d > 16;
        maxDiff = std::max(maxDiff, d);
      }
    }
    out << std::left << std::setw(10) << shadingModelName(models[k]) << std::right << std::setw(10)
        << std::setprecision(3) << ms[k] << std::setw(10) << maxDiff << std::setw(11)
        << std::setprecision(3) << double(sum) / (double(w) * h) << std::setw(11) << over << "\n";
  }
  out << "layout: top flat, gouraud, phong, hybrid; below each its |difference| to phong "
         "(black 0, red, yellow, white >= 96/255)\n";
  HeadlessRenderer::writePng(grid, output);
  return 0;
}

int launchGui(const std::vector<std::string>& files, std::ostream& err)
{
  const std::string gui = executableDir() + "/" + PARALLAX_GUI_EXECUTABLE;
  if (::access(gui.c_str(), X_OK) != 0)
  {
    err << "parallax: error: the desktop app " << gui
        << " is not installed (build with -DPARALLAX_BUILD_GUI=ON); render headless with "
           "'parallax render FILE --output out.png'\n";
    return ExitUsage;
  }
  std::vector<std::string> args{ gui };
  args.insert(args.end(), files.begin(), files.end());
  std::vector<char*> argv;
  for (auto& a : args)
  {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  ::execv(gui.c_str(), argv.data());
  err << "parallax: error: cannot start " << gui << ": " << std::strerror(errno) << "\n";
  return ExitFailure;
}
} // namespace

int CommandLine::run(int argc, char** argv, std::ostream& out, std::ostream& err)
{
  CLI::App app{ "Parallax: a VTK-based virtual-reality visualisation workbench.\n"
                "Without a command, opens the desktop app on the bundled demo scene.",
    "parallax" };
  app.set_version_flag("--version", std::string("parallax ") + version());
  app.require_subcommand(0, 1);
  app.fallthrough(); // global options (-v) may follow the subcommand
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Print informational messages on stderr");
  std::vector<std::string> pluginPaths;
  app.add_option("--plugin-path", pluginPaths, "Also load plugins from this folder (repeatable)");

  std::vector<std::string> viewFiles;
  CLI::App* view = app.add_subcommand("view", "Open files or a scene in the desktop app");
  view->add_option("files", viewFiles, "Scene (*.parallax.json) or data files")->required();

  std::string renderInput, renderOutput, renderSize = "1280x720", renderCamera;
  std::string camPosition, camFocal, camUp;
  double camAngle = 0.0, zoom = 1.0;
  bool keepGoing = false, timing = false;
  CLI::App* render =
    app.add_subcommand("render", "Render a scene or data file to a PNG, headless (no display)");
  render->add_option("input", renderInput, "Scene (*.parallax.json) or data file")->required();
  render->add_option("-o,--output", renderOutput, "PNG file to write")->required();
  render->add_option("-s,--size", renderSize, "Image size WxH")->capture_default_str();
  render->add_option("-c,--camera",
    renderCamera,
    "Named view: default, front, back, left, right, top, bottom, iso (default: the scene's "
    "camera)");
  render->add_option("--camera-position", camPosition, "Camera position x,y,z");
  render->add_option("--camera-focal-point", camFocal, "Camera focal point x,y,z");
  render->add_option("--camera-view-up", camUp, "Camera view-up vector x,y,z");
  render->add_option("--camera-view-angle", camAngle, "Vertical view angle in degrees")
    ->check(CLI::Range(1.0, 179.0));
  render->add_option("--zoom", zoom, "Zoom factor (> 1 magnifies)")->check(CLI::PositiveNumber);
  render->add_flag("--keep-going", keepGoing, "Render the rest when some objects fail to load");
  // Plugins/#9 hook: a named render pass (built-in or from a plugin; `parallax passes`).
  std::string renderPass;
  render->add_option("--pass",
    renderPass,
    "Render pass: sobel, blur, ssao, edl, fxaa, tone-mapping, depth-of-field, ssaa or one a "
    "plugin adds (list them with 'parallax passes'); with --display it draws each eye. "
    "Default: the scene's extensions.render_pass ('default' renders without one)");
  render->add_flag("--timing", timing, "Print load and frame times on stderr");
  std::string renderDisplay, renderHead, renderStereo;
  bool renderTile = false, noFit = false;
  render->add_option("-d,--display",
    renderDisplay,
    "Viewer-centred: display configuration (monitor, workbench, cave4, cave5 or a .json file); "
    "writes OUTPUT-<screen>.png per screen. A scene's own display section is used by default; "
    "'none' renders without it");
  render->add_option("--head",
    renderHead,
    "Viewer-centred: head pose x,y,z[,yaw,pitch,roll] (default: 0.6 m before the first screen)");
  render->add_option("--stereo",
    renderStereo,
    "Viewer-centred: mono, left, right, anaglyph, red-green, side-by-side, "
    "side-by-side-squeezed, top-bottom, row-interlaced, column-interlaced, checkerboard, "
    "quad-buffer (default: mono)");
  render->add_flag("--tile", renderTile, "Viewer-centred: one image of all screens");
  std::string renderBackend = "opengl", shading = "phong", culling = "on";
  int depthBits = 24, threads = 0;
  render
    ->add_option("--renderer",
      renderBackend,
      "opengl (Mesa through OSMesa) or software (the lecture's pipeline, no OpenGL)")
    ->check(CLI::IsMember({ "opengl", "software" }))
    ->capture_default_str();
  render
    ->add_option("--shading",
      shading,
      "flat, gouraud (lighting per vertex), phong (per pixel) or hybrid (every 2nd pixel)")
    ->check(CLI::IsMember({ "flat", "gouraud", "phong", "hybrid" }))
    ->capture_default_str();
  render->add_option("--culling", culling, "Software renderer: backface culling on or off")
    ->check(CLI::IsMember({ "on", "off" }))
    ->capture_default_str();
  render->add_option("--depth-bits", depthBits, "Software renderer: z-buffer bits (1..32)")
    ->check(CLI::Range(1, 32))
    ->capture_default_str();
  render
    ->add_option("--threads", threads, "Software renderer: threads (image bands); 0 = all cores")
    ->check(CLI::Range(0, 256))
    ->capture_default_str();
  // The shading section's settings (both renderers): reflection coefficients for every
  // object, the highlight term, lights and user clipping planes.
  std::string specular;
  std::optional<double> ka, kd, ks, exponent;
  std::vector<std::string> lights, clipPlanes;
  render
    ->add_option("--specular",
      specular,
      "Highlight term: phong (reflection vector R.V) or blinn (halfway vector N.H)")
    ->check(CLI::IsMember({ "phong", "blinn" }));
  render->add_option("--ka", ka, "Ambient reflection coefficient of every object (0..1)")
    ->check(CLI::Range(0.0, 1.0));
  render->add_option("--kd", kd, "Diffuse reflection coefficient of every object (0..1)")
    ->check(CLI::Range(0.0, 1.0));
  render->add_option("--ks", ks, "Specular reflection coefficient of every object (0..1)")
    ->check(CLI::Range(0.0, 1.0));
  render->add_option("--exponent", exponent, "Specular exponent n of every object (0..128)")
    ->check(CLI::Range(0.0, 128.0));
  render
    ->add_option("--light",
      lights,
      "Replace the lights (repeatable): directional:x,y,z[:camera|world][:I] or point:x,y,z[:I]")
    ->take_all();
  render
    ->add_option("--clip-plane",
      clipPlanes,
      "Add a user clipping plane nx,ny,nz,d keeping n.x + d >= 0 (repeatable, up to 6)")
    ->take_all();
  render->add_flag("--no-fit",
    noFit,
    "Viewer-centred: scene coordinates are room metres (default: fit the scene to the display)");
  // Dataset exploration (Parallax::Exploration's render extension carries these out).
  std::string colorBy, colorMap, colorRange, volumePreset;
  std::vector<std::string> slices;
  bool logScale = false, noScalarBar = false, volume = false;
  render->add_option("--color-by",
    colorBy,
    "Colour by a point or cell array: [point:|cell:]NAME[:COMPONENT|magnitude]");
  render->add_option("--colormap",
    colorMap,
    "Colour map: viridis, plasma, inferno, magma, cividis, cool-warm, blue-red, categorical, "
    "grey (default viridis)");
  render->add_option("--range", colorRange, "Custom colour range MIN,MAX (default: the data's)");
  render->add_flag("--log", logScale, "Log10 colour scale (the range must be positive)");
  render->add_flag("--no-scalar-bar", noScalarBar, "No scalar bar for --color-by");
  render->add_flag("--volume", volume, "Volume-render image data (vtkSmartVolumeMapper)");
  render->add_option("--volume-preset",
    volumePreset,
    "Transfer function: ct-bone, ct-soft-tissue, mr or auto (default: from the data range)");
  render->add_option("--slice",
    slices,
    "Slice image data: x|y|z:POSITION or oblique:OX,OY,OZ:NX,NY,NZ in world units (repeat "
    "for several planes)");

  std::vector<std::string> infoFiles;
  bool infoJson = false;
  CLI::App* info = app.add_subcommand("info", "Describe files: type, bounds, counts, arrays");
  info->add_option("files", infoFiles, "Files to describe")->required();
  info->add_flag("--json", infoJson, "Print JSON (an array when several files are given)");

  CLI::App* formats = app.add_subcommand("formats", "List the readable file formats and sources");

  std::string projDisplay, projHead, projEye;
  bool projJson = false;
  double projIpd = -1.0, projNear = -1.0, projFar = -1.0;
  CLI::App* projection = app.add_subcommand(
    "projection", "Print the viewer-centred view and projection matrices of every screen and eye");
  projection
    ->add_option("-d,--display",
      projDisplay,
      "Display configuration: monitor, workbench, cave4, cave5 or a .json file")
    ->required();
  projection->add_option("--head", projHead, "Head pose x,y,z[,yaw,pitch,roll] (metres, degrees)")
    ->required();
  projection->add_option("--eye", projEye, "Only this eye: left, right or centre");
  projection->add_option(
    "--ipd", projIpd, "Interpupillary distance in metres (default: the display's)");
  projection->add_option("--near", projNear, "Near distance in metres (default: the display's)");
  projection->add_option("--far", projFar, "Far distance in metres (default: the display's)");
  projection->add_flag("--json", projJson, "Print JSON");

  std::string compareInput, compareOutput, compareSize = "480x270";
  int compareThreads = 0;
  CLI::App* compare = app.add_subcommand("compare",
    "Flat, Gouraud, Phong and hybrid shading side by side, with difference heat maps against "
    "Phong (software renderer)");
  compare->add_option("input", compareInput, "Scene or data file")->required();
  compare->add_option("-o,--output", compareOutput, "PNG file to write")->required();
  compare->add_option("-s,--size", compareSize, "Size of one panel WxH")->capture_default_str();
  compare->add_option("--threads", compareThreads, "Threads (0 = all cores)")
    ->check(CLI::Range(0, 256));

  std::string percDisplay, percTrue, percAssumed, percScreen, percCsv, percPlot;
  double percBehind = 1.0, percFront = -1.0;
  int percSamples = 41;
  CLI::App* perception = app.add_subcommand(
    "perception", "Where a viewer at the true head perceives points rendered for the assumed head");
  perception->add_option("-d,--display", percDisplay, "Display configuration")->required();
  perception->add_option("--true-head", percTrue, "The viewer's real head x,y,z[,yaw,pitch,roll]")
    ->required();
  perception->add_option("--assumed-head", percAssumed, "The head the images were rendered for")
    ->required();
  perception->add_option("--screen", percScreen, "Screen name (default: the first)");
  perception->add_option("--behind", percBehind, "Sample up to this far behind the screen (m)")
    ->capture_default_str();
  perception->add_option("--front",
    percFront,
    "Sample up to this far in front of the screen (m; default 90 % of the eye distance)");
  perception->add_option("--samples", percSamples, "Number of samples")
    ->check(CLI::Range(2, 100000))
    ->capture_default_str();
  perception->add_option("--csv", percCsv, "Write the samples as CSV");
  perception->add_option("--plot", percPlot, "Write a chart of the deviations as PNG");

  // Subcommands of the feature areas (tools/cli/commands/*.cxx).
  std::vector<std::pair<std::unique_ptr<CliCommand>, CLI::App*>> extraCommands;
  for (const auto& factory : cliCommandFactories())
  {
    std::unique_ptr<CliCommand> command = factory();
    CLI::App* sub = command->setup(app);
    extraCommands.emplace_back(std::move(command), sub);
  }

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp&)
  {
    out << app.help();
    return 0;
  }
  catch (const CLI::CallForAllHelp&)
  {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  }
  catch (const CLI::CallForVersion&)
  {
    out << "parallax " << version() << "\n";
    return 0;
  }
  catch (const CLI::ParseError& e)
  {
    err << "parallax: error: " << e.what() << " (see 'parallax --help')\n";
    return ExitUsage;
  }

  StreamReporter reporter(err, verbose ? Severity::Info : Severity::Warning);
  vtkPxOutputWindow::Install(&reporter);

  try
  {
    runCliStartup();
    loadCliPlugins(pluginPaths, reporter);
    for (auto& [command, sub] : extraCommands)
    {
      if (app.got_subcommand(sub))
      {
        return command->run(out, err, reporter);
      }
    }
    if (app.got_subcommand(view))
    {
      return launchGui(viewFiles, err);
    }
    if (app.got_subcommand(projection))
    {
      return printProjection(
        projDisplay, projHead, projEye, projIpd, projNear, projFar, projJson, out, reporter);
    }
    if (app.got_subcommand(compare))
    {
      int w = 0, h = 0;
      if (!parseSize(compareSize, w, h))
      {
        err << "parallax: error: --size: expected WxH such as 480x270, got '" << compareSize
            << "'\n";
        return ExitUsage;
      }
      return compareShadings(loadInput(compareInput), w, h, compareThreads, compareOutput, out);
    }
    if (app.got_subcommand(perception))
    {
      return printPerception(percDisplay,
        percTrue,
        percAssumed,
        percScreen,
        percBehind,
        percFront,
        percSamples,
        percCsv,
        percPlot,
        out);
    }
    if (app.got_subcommand(formats))
    {
      out << "Readable files:\n";
      out << "  Parallax scene  *.parallax.json\n";
      for (const auto& e : ReaderRegistry::instance().entries())
      {
        out << "  " << e.Name << " ";
        for (const auto& ext : e.Extensions)
        {
          out << " *" << ext;
        }
        out << "\n";
      }
      out << "Procedural sources (scene files, \"object\": {\"source\": ...}):\n";
      for (const auto& s : ProceduralSources::all())
      {
        out << "  " << s.Name << ": " << s.Help << "\n";
      }
      return 0;
    }
    if (app.got_subcommand(info))
    {
      std::vector<std::string> json;
      for (const auto& file : infoFiles)
      {
        if (SceneFile::isSceneFile(file))
        {
          const Scene scene = SceneFile::load(file);
          if (infoJson)
          {
            json.push_back(describeSceneJson(scene, file));
          }
          else
          {
            out << describeScene(scene, file) << (infoFiles.size() > 1 ? "\n" : "");
          }
          continue;
        }
        if (const CliInfoProvider* provider = findCliInfoProvider(file))
        {
          const nlohmann::json facts = provider->Describe(file, reporter);
          if (infoJson)
          {
            json.push_back(facts.dump(2));
          }
          else
          {
            out << (provider->Text ? provider->Text(facts) : facts.dump(2) + "\n")
                << (infoFiles.size() > 1 ? "\n" : "");
          }
          continue;
        }
        vtkSmartPointer<vtkDataObject> data = ReaderRegistry::instance().read(file, &reporter);
        DatasetInfo facts = DatasetInfo::describe(data);
        facts.File = file;
        facts.Format = ReaderRegistry::instance().find(file)->Name;
        std::error_code ec;
        if (std::filesystem::is_regular_file(file, ec))
        {
          facts.FileSize = static_cast<long long>(std::filesystem::file_size(file, ec));
        }
        if (infoJson)
        {
          json.push_back(facts.toJson());
        }
        else
        {
          out << facts.toText() << (infoFiles.size() > 1 ? "\n" : "");
        }
      }
      if (infoJson)
      {
        if (json.size() == 1)
        {
          out << json.front() << "\n";
        }
        else
        {
          out << "[\n";
          for (std::size_t i = 0; i < json.size(); ++i)
          {
            out << json[i] << (i + 1 < json.size() ? ",\n" : "\n");
          }
          out << "]\n";
        }
      }
      return 0;
    }
    if (app.got_subcommand(render))
    {
      RenderOptions options;
      if (!parseSize(renderSize, options.Width, options.Height))
      {
        err << "parallax: error: --size: expected WxH such as 1280x720, got '" << renderSize
            << "'\n";
        return ExitUsage;
      }
      if (!renderCamera.empty())
      {
        CameraPreset preset;
        if (!parseCameraPreset(renderCamera, preset))
        {
          err << "parallax: error: --camera: unknown view '" << renderCamera
              << "' (expected default, front, back, left, right, top, bottom or iso)\n";
          return ExitUsage;
        }
        options.Preset = preset;
      }
      const std::pair<const std::string*, std::optional<Vec3>*> vectors[] = { { &camPosition,
                                                                                &options.Position },
        { &camFocal, &options.FocalPoint },
        { &camUp, &options.ViewUp } };
      for (const auto& [text, target] : vectors)
      {
        if (!text->empty())
        {
          Vec3 v;
          if (!parseVec3(*text, v))
          {
            err << "parallax: error: camera vectors are x,y,z (three numbers), got '" << *text
                << "'\n";
            return ExitUsage;
          }
          *target = v;
        }
      }
      if (camAngle > 0.0)
      {
        options.ViewAngle = camAngle;
      }
      options.Zoom = zoom;
      options.Strict = !keepGoing;
      options.ColorBy = colorBy;
      options.ColorMap = colorMap;
      options.LogScale = logScale;
      options.ScalarBar = !noScalarBar;
      options.Volume = volume || !volumePreset.empty();
      options.VolumePreset = volumePreset;
      options.Slices = slices;
      if (!colorRange.empty())
      {
        double lo = 0.0, hi = 0.0;
        char comma = 0, extra = 0;
        std::istringstream in(colorRange);
        if (!(in >> lo >> comma >> hi) || comma != ',' || (in >> extra) || !(lo < hi))
        {
          err << "parallax: error: --range: expected MIN,MAX with MIN < MAX, got '" << colorRange
              << "'\n";
          return ExitUsage;
        }
        options.ColorRange = std::array<double, 2>{ lo, hi };
      }
      if ((options.hasExploration() || !colorMap.empty() || !colorRange.empty() || logScale) &&
          (!renderDisplay.empty() || renderBackend != "opengl"))
      {
        err << "parallax: error: --color-by, --colormap, --range, --log, --volume and --slice "
               "work with the OpenGL renderer without --display\n";
        return ExitUsage;
      }
      if (!std::filesystem::is_directory(std::filesystem::absolute(renderOutput).parent_path()))
      {
        err << "parallax: error: " << renderOutput << ": the output folder does not exist\n";
        return ExitUsage;
      }

      // A scene that stores a display set-up renders viewer-centred unless --display says
      // otherwise ("--display none": a plain render).
      std::optional<ViewerSetup> stored;
      std::optional<Scene> preloaded;
      if (renderDisplay.empty() && SceneFile::isSceneFile(renderInput))
      {
        preloaded = loadInput(renderInput);
        if (preloaded->Extensions.count("display"))
        {
          const auto& ext = preloaded->Extensions;
          stored = ViewerSetup::fromSceneSections(ext.at("display"),
            ext.count("head_pose") ? ext.at("head_pose") : std::string(),
            renderInput,
            preloaded->BaseDir);
          renderDisplay = "scene";
        }
      }
      if (renderDisplay == "none")
      {
        renderDisplay.clear();
      }
      if (renderDisplay.empty() && (!renderHead.empty() || !renderStereo.empty() || renderTile))
      {
        err << "parallax: error: --head, --stereo and --tile need --display\n";
        return ExitUsage;
      }
      if (!renderDisplay.empty())
      {
        ViewerOptions viewer;
        viewer.Display = stored ? stored->Display : DisplayConfiguration::find(renderDisplay);
        if (renderStereo.empty() && stored && !stored->Stereo.empty())
        {
          renderStereo = stored->Stereo;
        }
        if (!renderHead.empty())
        {
          viewer.Head = HeadPose::parse(renderHead);
        }
        else if (stored && stored->HasHead)
        {
          viewer.Head = stored->Head;
        }
        else
        {
          const Screen& first = viewer.Display.Screens.front();
          const Vec3 c = first.centre(), n = first.normal();
          viewer.Head.Position = { c[0] + 0.6 * n[0], c[1] + 0.6 * n[1], c[2] + 0.6 * n[2] };
        }
        if (!renderStereo.empty() && !parseStereoMode(renderStereo, viewer.Mode))
        {
          err << "parallax: error: --stereo: unknown mode '" << renderStereo
              << "' (see 'parallax render --help')\n";
          return ExitUsage;
        }
        if (render->count("--size") > 0)
        {
          viewer.EyeWidth = options.Width;
          viewer.EyeHeight = options.Height;
        }
        viewer.FitToDisplay = !noFit;
        viewer.Strict = !keepGoing;
        viewer.Pass = renderPass; // plugins/#9 hook: the pass draws each eye
        const Scene scene = preloaded ? *preloaded : loadInput(renderInput);
        if (viewer.Pass.empty())
        {
          viewer.Pass = SceneChoices::renderPass(scene); // plugins/#9: the scene's pass
        }
        HeadlessRenderer renderer(&reporter);
        const auto images = renderer.renderViewerCentred(scene, viewer);
        if (renderTile)
        {
          HeadlessRenderer::writePng(HeadlessRenderer::tile(images), renderOutput);
          reporter.info("wrote " + renderOutput);
        }
        std::size_t written = 0;
        const std::filesystem::path outPath(renderOutput);
        for (const auto& image : images)
        {
          if (!image.Skipped.empty())
          {
            reporter.warning("screen '" + image.Screen + "' skipped: " + image.Skipped);
            continue;
          }
          ++written;
          if (!renderTile)
          {
            const std::string name =
              (outPath.parent_path() /
                (outPath.stem().string() + "-" + image.Screen + outPath.extension().string()))
                .string();
            HeadlessRenderer::writePng(image.Image, name);
            reporter.info("wrote " + name);
          }
        }
        if (written == 0)
        {
          throw Error(renderDisplay, "the head is behind every screen; nothing was rendered");
        }
        if (timing)
        {
          err << "frame-ms: " << renderer.lastFrameMilliseconds() << " (last screen)\n";
        }
        return 0;
      }

      const bool software = renderBackend == "software";
      if (!software && (render->count("--depth-bits") || render->count("--threads")))
      {
        err << "parallax: error: --depth-bits and --threads are options of the software "
               "renderer (add --renderer software)\n";
        return ExitUsage;
      }
      // The GPU path has the four models too (shader replacements, pxGpuShading.h).
      if (render->count("--shading"))
      {
        options.Shading = shading;
      }
      options.BackfaceCulling = culling == "on" && render->count("--culling") > 0;
      options.Pass = renderPass; // plugins/#9 hook
      if (software && !renderPass.empty())
      {
        err << "parallax: error: --pass is an option of the OpenGL renderer\n";
        return ExitUsage;
      }
      const auto start = std::chrono::steady_clock::now();
      Scene scene = preloaded ? *preloaded : loadInput(renderInput);
      if (options.Pass.empty() && !software)
      {
        options.Pass = SceneChoices::renderPass(scene); // plugins/#9: the scene's pass
      }
      {
        ShadingOverrides overrides;
        if (!specular.empty())
        {
          PhongReflection::Highlight highlight{};
          ShadingSettings::parseHighlight(specular, highlight);
          overrides.Highlight = highlight;
        }
        overrides.Look.Ambient = ka;
        overrides.Look.Diffuse = kd;
        overrides.Look.Specular = ks;
        overrides.Look.SpecularPower = exponent;
        for (const std::string& light : lights)
        {
          overrides.Lights.push_back(ShadingOverrides::parseLight(light));
        }
        for (const std::string& plane : clipPlanes)
        {
          overrides.ClipPlanes.push_back(ClipPlane::parse(plane));
        }
        if (!overrides.empty())
        {
          overrides.applyTo(scene); // throws parallax::Error naming the option
        }
      }
      if (software)
      {
        return renderSoftware(scene,
          options,
          shading,
          culling == "on",
          depthBits,
          threads,
          renderOutput,
          timing,
          err,
          reporter);
      }
      HeadlessRenderer renderer(&reporter);
      vtkSmartPointer<vtkImageData> image = renderer.render(scene, options);
      HeadlessRenderer::writePng(image, renderOutput);
      if (timing)
      {
        const double total =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
        err << "frame-ms: " << renderer.lastFrameMilliseconds() << "\n";
        err << "total-ms: " << total << "\n";
      }
      reporter.info("wrote " + renderOutput);
      return 0;
    }
    // No subcommand: the desktop app on the demo scene.
    return launchGui({}, err);
  }
  catch (const Error& e)
  {
    err << "parallax: error: " << e.what() << "\n";
    return ExitUsage;
  }
  catch (const std::exception& e)
  {
    err << "parallax: error: " << e.what() << "\n";
    return ExitFailure;
  }
}
} // namespace parallax
