// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin listing cost: reading the metadata of 20 plugins without loading them, and scanning
// plus registering (the libraries are mapped after the first iteration, so this is the
// registration cost; bench_plugins.sh measures first loads in fresh processes).
#include "pxFilterRegistry.h"
#include "pxPluginManager.h"
#include "pxReaderRegistry.h"
#include "pxRenderPassRegistry.h"

#include <benchmark/benchmark.h>

namespace
{
void BM_ScanMetadata20(benchmark::State& state)
{
  for (auto _ : state)
  {
    parallax::ReaderRegistry readers;
    parallax::FilterRegistry filters;
    parallax::PluginManager manager(readers, filters);
    manager.addSearchPath(PARALLAX_BENCH_PLUGIN_DIR);
    manager.scan();
    benchmark::DoNotOptimize(manager.plugins().size());
  }
}
BENCHMARK(BM_ScanMetadata20)->Unit(benchmark::kMillisecond);

void BM_ScanAndRegister20(benchmark::State& state)
{
  for (auto _ : state)
  {
    parallax::ReaderRegistry readers;
    parallax::FilterRegistry filters;
    parallax::PluginManager manager(readers, filters);
    manager.addSearchPath(PARALLAX_BENCH_PLUGIN_DIR);
    manager.scan();
    benchmark::DoNotOptimize(manager.loadAll());
  }
}
BENCHMARK(BM_ScanAndRegister20)->Unit(benchmark::kMillisecond);

// Registry lookups with the built-ins plus the 20 plugins' entries (the lookups every scene
// object, `apply` and `render --pass` make): by file name (extension) and by filter name.
void BM_ReaderLookup(benchmark::State& state)
{
  parallax::ReaderRegistry readers;
  parallax::ReaderRegistry::registerBuiltins(readers);
  parallax::FilterRegistry filters;
  parallax::PluginManager manager(readers, filters);
  manager.addSearchPath(PARALLAX_BENCH_PLUGIN_DIR);
  manager.scan();
  manager.loadAll();
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(readers.find("/data/scan/part.bench20"));
  }
}
BENCHMARK(BM_ReaderLookup);

void BM_FilterLookup(benchmark::State& state)
{
  parallax::ReaderRegistry readers;
  parallax::FilterRegistry filters;
  parallax::FilterRegistry::registerBuiltins(filters);
  parallax::PluginManager manager(readers, filters);
  manager.addSearchPath(PARALLAX_BENCH_PLUGIN_DIR);
  manager.scan();
  manager.loadAll();
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(filters.find("bench_20"));
  }
}
BENCHMARK(BM_FilterLookup);

void BM_RenderPassLookup(benchmark::State& state)
{
  const parallax::RenderPassRegistry& passes = parallax::RenderPassRegistry::instance();
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(passes.find("ssaa"));
  }
}
BENCHMARK(BM_RenderPassLookup);
} // namespace

BENCHMARK_MAIN();
