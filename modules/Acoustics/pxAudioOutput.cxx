// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxAudioOutput.h"

#include "pxError.h"

#include <alsa/asoundlib.h>
#include <jack/jack.h>
#include <portaudio.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdarg>
#include <cstdlib>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <thread>

namespace parallax
{
namespace
{
const char* const Subject = "audio output";

// ALSA prints every failed probe of a missing card to stderr, and JACK every failed attempt
// to reach a server; PortAudio probes both. Failures reach the caller as parallax::Error.
void silentAlsa(const char*, int, const char*, int, const char*, ...) {}
void silentJack(const char*) {}

/**
 * PortAudio's ALSA host API aborts the process (an assert in BuildDeviceList) when ALSA's
 * configuration does not load, e.g. with ALSA_CONFIG_PATH pointing at a missing or empty file:
 * check it first and say so instead.
 */
void checkAlsaConfiguration()
{
  int e = snd_config_update();
  snd_config_t* pcm = nullptr;
  if (e >= 0 && (!snd_config || snd_config_search(snd_config, "pcm", &pcm) < 0))
  {
    e = -ENOENT;
  }
  if (e < 0)
  {
    const char* path = std::getenv("ALSA_CONFIG_PATH");
    throw Error(Subject,
      std::string("no sound output device: ALSA's configuration does not load (") +
        (path ? std::string("ALSA_CONFIG_PATH=") + path + ": " : std::string()) + snd_strerror(e) +
        "); render to a file with --output instead");
  }
}

/** Pa_Initialize / Pa_Terminate for a scope. */
class PortAudioSession
{
public:
  PortAudioSession()
  {
    static std::once_flag once;
    std::call_once(once,
      []
      {
        snd_lib_error_set_handler(&silentAlsa);
        jack_set_error_function(&silentJack);
        jack_set_info_function(&silentJack);
      });
    checkAlsaConfiguration();
    const PaError e = Pa_Initialize();
    if (e != paNoError)
    {
      throw Error(Subject, std::string("PortAudio does not start: ") + Pa_GetErrorText(e));
    }
  }
  ~PortAudioSession() { Pa_Terminate(); }
  PortAudioSession(const PortAudioSession&) = delete;
  PortAudioSession& operator=(const PortAudioSession&) = delete;
};

std::vector<AudioOutput::Device> listDevices()
{
  std::vector<AudioOutput::Device> list;
  const PaDeviceIndex def = Pa_GetDefaultOutputDevice();
  const int count = Pa_GetDeviceCount();
  for (int i = 0; i < count; ++i)
  {
    const PaDeviceInfo* d = Pa_GetDeviceInfo(i);
    if (!d || d->maxOutputChannels < 2)
    {
      continue;
    }
    AudioOutput::Device dev;
    dev.Index = i;
    dev.Name = d->name ? d->name : "";
    const PaHostApiInfo* api = Pa_GetHostApiInfo(d->hostApi);
    dev.HostApi = api && api->name ? api->name : "";
    dev.Channels = d->maxOutputChannels;
    dev.DefaultSampleRate = d->defaultSampleRate;
    dev.LowLatency = d->defaultLowOutputLatency;
    dev.HighLatency = d->defaultHighOutputLatency;
    dev.Default = i == def;
    list.push_back(dev);
  }
  return list;
}

std::string lower(std::string s)
{
  std::transform(s.begin(),
    s.end(),
    s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const AudioOutput::Device& choose(const std::vector<AudioOutput::Device>& list,
  const std::string& wanted)
{
  if (list.empty())
  {
    throw Error(Subject,
      "no sound output device: " + AudioOutput::version() +
        " found no device with two output channels (no sound card, no ALSA device, no JACK "
        "server); render to a file with --output instead");
  }
  if (wanted.empty())
  {
    for (const auto& d : list)
    {
      if (d.Default)
      {
        return d;
      }
    }
    return list.front();
  }
  for (const auto& d : list)
  {
    if (d.Name == wanted)
    {
      return d;
    }
  }
  for (const auto& d : list)
  {
    if (lower(d.Name).find(lower(wanted)) != std::string::npos)
    {
      return d;
    }
  }
  if (!wanted.empty() &&
      std::all_of(
        wanted.begin(), wanted.end(), [](unsigned char c) { return std::isdigit(c) != 0; }))
  {
    const int index = std::stoi(wanted);
    for (const auto& d : list)
    {
      if (d.Index == index)
      {
        return d;
      }
    }
  }
  std::string names;
  for (const auto& d : list)
  {
    names += (names.empty() ? "" : ", ") + ("'" + d.Name + "'");
  }
  throw Error(Subject, "no output device matches '" + wanted + "' (devices: " + names + ")");
}
}

struct AudioOutput::Impl
{
  PortAudioSession Session;
  PaStream* Stream = nullptr;
  Fill Source;
  StreamInfo Info;
  std::atomic<long long> Blocks{ 0 };
  std::atomic<long long> Underflows{ 0 };
  std::atomic<bool> Ended{ false };
  std::mutex ErrorMutex;
  std::string Failure;

  static int callback(const void*,
    void* output,
    unsigned long frames,
    const PaStreamCallbackTimeInfo*,
    PaStreamCallbackFlags flags,
    void* user)
  {
    auto* self = static_cast<Impl*>(user);
    auto** out = static_cast<float**>(output);
    if (flags & paOutputUnderflow)
    {
      ++self->Underflows;
    }
    bool more = false;
    try
    {
      more = self->Source(out[0], out[1], static_cast<int>(frames));
    }
    catch (const std::exception& e)
    {
      std::lock_guard<std::mutex> lock(self->ErrorMutex);
      self->Failure = e.what();
      std::fill(out[0], out[0] + frames, 0.0f);
      std::fill(out[1], out[1] + frames, 0.0f);
      return paAbort;
    }
    ++self->Blocks;
    if (!more)
    {
      self->Ended = true;
      return paComplete;
    }
    return paContinue;
  }
};

std::string AudioOutput::StreamInfo::text() const
{
  std::ostringstream s;
  s << std::setprecision(10) << "'" << this->Device << "' (" << this->HostApi << "), "
    << this->SampleRate << std::setprecision(4) << " Hz, block " << this->BlockSize << " frames ("
    << this->BlockSize / this->SampleRate * 1e3 << " ms), output latency "
    << this->OutputLatency * 1e3 << " ms, input latency " << this->InputLatency * 1e3 << " ms";
  return s.str();
}

std::vector<AudioOutput::Device> AudioOutput::outputDevices()
{
  PortAudioSession session;
  return listDevices();
}

std::string AudioOutput::version()
{
  const char* text = Pa_GetVersionText();
  return text ? text : "PortAudio";
}

AudioOutput::AudioOutput(const Options& options, Fill fill)
  : P(std::make_unique<Impl>())
{
  if (!fill)
  {
    throw Error(Subject, "nothing to play");
  }
  if (options.BlockSize < 16 || options.BlockSize > 65536)
  {
    throw Error(Subject, "block size must be 16 to 65536 frames");
  }
  const std::vector<Device> list = listDevices();
  const Device& dev = choose(list, options.Device);
  PaStreamParameters out{};
  out.device = dev.Index;
  out.channelCount = 2;
  out.sampleFormat = paFloat32 | paNonInterleaved;
  out.suggestedLatency = options.Latency >= 0 ? options.Latency : dev.LowLatency;
  out.hostApiSpecificStreamInfo = nullptr;
  const PaError supported = Pa_IsFormatSupported(nullptr, &out, options.SampleRate);
  if (supported != paFormatIsSupported)
  {
    std::ostringstream s;
    s << "device '" << dev.Name << "' cannot play two channels at " << options.SampleRate
      << " Hz: " << Pa_GetErrorText(supported);
    throw Error(Subject, s.str());
  }
  this->P->Source = std::move(fill);
  const PaError e = Pa_OpenStream(&this->P->Stream,
    nullptr,
    &out,
    options.SampleRate,
    static_cast<unsigned long>(options.BlockSize),
    paNoFlag,
    &Impl::callback,
    this->P.get());
  if (e != paNoError)
  {
    this->P->Stream = nullptr;
    throw Error(Subject, "cannot open '" + dev.Name + "': " + Pa_GetErrorText(e));
  }
  const PaStreamInfo* si = Pa_GetStreamInfo(this->P->Stream);
  this->P->Info.Device = dev.Name;
  this->P->Info.HostApi = dev.HostApi;
  this->P->Info.SampleRate = si ? si->sampleRate : options.SampleRate;
  this->P->Info.BlockSize = options.BlockSize;
  this->P->Info.InputLatency = si ? si->inputLatency : 0;
  this->P->Info.OutputLatency = si ? si->outputLatency : 0;
}

AudioOutput::~AudioOutput()
{
  if (this->P && this->P->Stream)
  {
    Pa_AbortStream(this->P->Stream);
    Pa_CloseStream(this->P->Stream);
  }
}

const AudioOutput::StreamInfo& AudioOutput::info() const
{
  return this->P->Info;
}

void AudioOutput::start()
{
  const PaError e = Pa_StartStream(this->P->Stream);
  if (e != paNoError)
  {
    throw Error(Subject, "cannot start '" + this->P->Info.Device + "': " + Pa_GetErrorText(e));
  }
}

void AudioOutput::stop()
{
  if (Pa_IsStreamStopped(this->P->Stream) == 0)
  {
    Pa_AbortStream(this->P->Stream);
  }
}

bool AudioOutput::active() const
{
  return Pa_IsStreamActive(this->P->Stream) == 1;
}

long long AudioOutput::blocks() const
{
  return this->P->Blocks.load();
}

long long AudioOutput::underflows() const
{
  return this->P->Underflows.load();
}

bool AudioOutput::wait(const std::function<bool()>& cancelled, double stallSeconds)
{
  using Clock = std::chrono::steady_clock;
  long long seen = this->blocks();
  Clock::time_point progress = Clock::now();
  for (;;)
  {
    {
      std::lock_guard<std::mutex> lock(this->P->ErrorMutex);
      if (!this->P->Failure.empty())
      {
        this->stop();
        throw Error(Subject, this->P->Failure);
      }
    }
    const int activity = Pa_IsStreamActive(this->P->Stream);
    if (activity < 0)
    {
      throw Error(Subject,
        "'" + this->P->Info.Device + "': " + Pa_GetErrorText(static_cast<PaError>(activity)));
    }
    if (activity == 0)
    {
      return true;
    }
    if (cancelled && cancelled())
    {
      this->stop();
      return false;
    }
    const long long now = this->blocks();
    if (now != seen)
    {
      seen = now;
      progress = Clock::now();
    }
    else if (!this->P->Ended &&
             std::chrono::duration<double>(Clock::now() - progress).count() > stallSeconds)
    {
      this->stop();
      std::ostringstream s;
      s << "'" << this->P->Info.Device << "' took no samples for " << stallSeconds
        << " s (the device does not play)";
      throw Error(Subject, s.str());
    }
    else if (this->P->Ended && std::chrono::duration<double>(Clock::now() - progress).count() >
                                 stallSeconds + this->P->Info.OutputLatency + 1.0)
    {
      // The last block was delivered but the stream does not drain: stop it.
      this->stop();
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}
} // namespace parallax
