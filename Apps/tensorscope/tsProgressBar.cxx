#include "tsProgressBar.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"

#include <cstdio>
#include <string>
#include <unistd.h>

namespace tensorscope::cli
{

ProgressBar::ProgressBar(bool enabled)
  : Enabled(enabled)
  , Terminal(isatty(fileno(stderr)) != 0)
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback(&ProgressBar::OnProgress);
}

ProgressBar::~ProgressBar()
{
  this->Done();
}

void ProgressBar::Watch(vtkAlgorithm* algorithm, const std::string& stage)
{
  this->Stages[algorithm] = stage;
  algorithm->AddObserver(vtkCommand::ProgressEvent, this->Callback);
}

void ProgressBar::OnProgress(vtkObject* caller, unsigned long, void* self, void*)
{
  auto* bar = static_cast<ProgressBar*>(self);
  auto* algorithm = static_cast<vtkAlgorithm*>(caller);
  const auto it = bar->Stages.find(algorithm);
  bar->Update(it != bar->Stages.end() ? it->second : algorithm->GetClassName(),
    algorithm->GetProgress());
}

void ProgressBar::Update(const std::string& stage, double fraction)
{
  if (!this->Enabled)
  {
    return;
  }
  if (stage != this->Stage)
  {
    this->Done();
    this->Stage = stage;
  }
  const int percent = static_cast<int>(100.0 * (fraction < 0 ? 0 : fraction > 1 ? 1 : fraction));
  if (percent == this->LastPercent)
  {
    return;
  }
  this->LastPercent = percent;
  if (!this->Terminal)
  {
    return; // a log file gets one line per stage, from Done()
  }
  const int width = 30, filled = percent * width / 100;
  std::fprintf(stderr, "\r%-22s [", this->Stage.c_str());
  for (int i = 0; i < width; ++i)
  {
    std::fputc(i < filled ? '#' : '.', stderr);
  }
  std::fprintf(stderr, "] %3d%%", percent);
  std::fflush(stderr);
}

void ProgressBar::Done()
{
  if (!this->Enabled || this->Stage.empty())
  {
    return;
  }
  if (this->Terminal)
  {
    std::fputc('\n', stderr);
  }
  else
  {
    std::fprintf(stderr, "%-22s done\n", this->Stage.c_str());
  }
  std::fflush(stderr);
  this->Stage.clear();
  this->LastPercent = -1;
}

} // namespace tensorscope::cli
