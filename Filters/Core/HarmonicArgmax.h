// HarmonicArgmax: reduces harmonic functions to cell labels as they are computed.
//
// Functions are added in increasing feature order; a vertex takes the feature whose value is
// largest, where values within 1e-10 of each other are a tie that the earlier (smaller) feature
// keeps, so labels depend neither on evaluation order nor on the solver's rounding. Vertices of a
// feature keep that feature (the first of those sharing a curve endpoint), with the value 1/k at a
// vertex shared by k features.
#ifndef tqm_HarmonicArgmax_h
#define tqm_HarmonicArgmax_h

#include "FeatureSet.h"

#include <algorithm>
#include <vector>

namespace tqm
{

class HarmonicArgmax
{
public:
  /// For functions given at `vertices` (each once; kept by reference, so they must outlive this)
  /// of a mesh of `vertexCount` vertices.
  HarmonicArgmax(int vertexCount, const std::vector<int>& vertices)
    : VertexCount(vertexCount)
    , Vertices(vertices)
    , Label(vertices.size(), -1)
    , Max(vertices.size(), -1.0)
    , LabelValue(vertices.size(), -1.0)
  {
  }

  /// Adds the function of `feature`, whose value at vertices[i] is values[i]. (Kept by position
  /// in `vertices`, so the loop runs over contiguous arrays.)
  void add(int feature, const double* values)
  {
    const size_t n = this->Vertices.size();
    int* label = this->Label.data();
    double* max = this->Max.data();
    double* labelValue = this->LabelValue.data();
    for (size_t i = 0; i < n; ++i)
    {
      take(feature, values[i], label[i], labelValue[i], max[i]);
    }
  }

  /// The rule at one vertex: `feature`, with `value` there, takes the label from the one holding
  /// it (its value `labelValue`) when it exceeds it by more than the tie tolerance; `max` is the
  /// largest value so far. Start from label -1 and values -1.
  static void take(int feature, double value, int& label, double& labelValue, double& max)
  {
    if (value > labelValue + tieTolerance)
    {
      labelValue = value;
      label = feature;
    }
    max = std::max(max, value);
  }

  /// Gives the feature vertices their features and returns labels and maxima per vertex (-1 and
  /// -1 at a vertex neither given nor of a feature).
  void finish(const FeatureSet& features, std::vector<int>& label, std::vector<double>& max) const
  {
    scatter(features, this->VertexCount, this->Vertices, this->Label, this->Max, label, max);
  }

  /// Per position in `vertices`: the label (a feature) and the largest value so far.
  const std::vector<int>& labels() const { return this->Label; }
  const std::vector<double>& maxima() const { return this->Max; }

  /// What finish() returns, from labels and maxima per position in `vertices` (found elsewhere by
  /// the same rule).
  static void scatter(const FeatureSet& features,
    int vertexCount,
    const std::vector<int>& vertices,
    const std::vector<int>& positionLabel,
    const std::vector<double>& positionMax,
    std::vector<int>& label,
    std::vector<double>& max)
  {
    label.assign(vertexCount, -1);
    max.assign(vertexCount, -1.0);
    for (size_t i = 0; i < vertices.size(); ++i)
    {
      label[vertices[i]] = positionLabel[i];
      max[vertices[i]] = positionMax[i];
    }
    std::vector<int> sharing(vertexCount, 0);
    for (const Feature& f : features.Features)
    {
      for (int v : f.Vertices)
      {
        ++sharing[v];
      }
    }
    for (int v = 0; v < vertexCount; ++v)
    {
      if (features.VertexFeature[v] >= 0)
      {
        label[v] = features.VertexFeature[v];
        max[v] = 1.0 / sharing[v];
      }
    }
  }

  /// Values within this of the label's do not take the label from it.
  static constexpr double tieTolerance = 1e-10;

private:
  const int VertexCount;
  const std::vector<int>& Vertices;
  std::vector<int> Label;         ///< per position in Vertices
  std::vector<double> Max;        ///< per position in Vertices
  std::vector<double> LabelValue; ///< per position in Vertices
};

} // namespace tqm

#endif
