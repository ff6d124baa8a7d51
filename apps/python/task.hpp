// whip.Task as Python holds it (task.cpp binds it; stepper.cpp adds its
// controller and simulator).
#pragma once
#include <memory>

#include "apps/python/module.hpp"
#include "apps/studies/task_study.hpp"

namespace whip::python {

struct PyTask {
  studies::TaskSetupOptions options;  // what the studies rebuild the task from
  studies::TaskSetup setup;
  std::shared_ptr<PyModel> model;     // the task's model as a whip.Model (built from options.model)
  const WhipTask& task() const { return *setup.task; }
};

}  // namespace whip::python
