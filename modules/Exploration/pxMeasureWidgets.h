// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMeasureWidgets_h
#define pxMeasureWidgets_h

#include "ParallaxExplorationModule.h"

#include "pxMeasure.h"

#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <functional>

class vtkAngleWidget;
class vtkCallbackCommand;
class vtkDistanceWidget;
class vtkObject;
class vtkRenderWindowInteractor;

namespace parallax
{
/**
 * VTK's measurement widgets on an interactor: a vtkDistanceWidget (two handles, a line and
 * its length) and a vtkAngleWidget (two rays from a vertex and the angle). Their handles can
 * be dragged in the view; distance() and angleDegrees() read the representations (the values
 * they label), and OnChange is called after each move. Qt-free, so the app's probe dock and
 * tests share it.
 */
class PARALLAXEXPLORATION_EXPORT MeasureWidgets
{
public:
  MeasureWidgets();
  ~MeasureWidgets();
  MeasureWidgets(const MeasureWidgets&) = delete;
  MeasureWidgets& operator=(const MeasureWidgets&) = delete;

  /** Show the distance widget on interactor, its handles at a and b (replaces a shown one). */
  void showDistance(vtkRenderWindowInteractor* interactor,
    const Measure::Point& a,
    const Measure::Point& b);
  /** Show the angle widget, its rays from vertex to a and to c. */
  void showAngle(vtkRenderWindowInteractor* interactor,
    const Measure::Point& a,
    const Measure::Point& vertex,
    const Measure::Point& c);
  /** Move the handles (what a drag does; OnChange is called). */
  void setDistancePoints(const Measure::Point& a, const Measure::Point& b);
  void setAnglePoints(const Measure::Point& a,
    const Measure::Point& vertex,
    const Measure::Point& c);
  /** Remove both widgets. */
  void clear();

  bool hasDistance() const { return this->Distance != nullptr; }
  bool hasAngle() const { return this->Angle != nullptr; }
  /** The distance widget's length (-1 without one). */
  double distance() const;
  /** The angle widget's angle in degrees (-1 without one). */
  double angleDegrees() const;
  /** The handles' world positions. */
  std::array<Measure::Point, 2> distancePoints() const;
  std::array<Measure::Point, 3> anglePoints() const;
  /** The interactor the widgets are on (null without widgets). */
  vtkRenderWindowInteractor* interactor() const;

  /** Called after a handle moved (interaction in the view or set*Points). */
  std::function<void()> OnChange;

private:
  static void onInteraction(vtkObject*, unsigned long, void* self, void*);
  static void onInteractorDeleted(vtkObject*, unsigned long, void* self, void*);
  void watch(vtkRenderWindowInteractor* interactor);

  vtkSmartPointer<vtkDistanceWidget> Distance;
  vtkSmartPointer<vtkAngleWidget> Angle;
  vtkSmartPointer<vtkCallbackCommand> Observer;
  vtkSmartPointer<vtkCallbackCommand> DeleteObserver;
  vtkWeakPointer<vtkRenderWindowInteractor> Watched; // the widgets go when it goes
};
} // namespace parallax

#endif
