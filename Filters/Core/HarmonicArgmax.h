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
  explicit HarmonicArgmax(int vertexCount)
    : Label(vertexCount, -1)
    , Max(vertexCount, -1.0)
    , LabelValue(vertexCount, -1.0)
  {
  }

  /// Adds the function of `feature`, whose value at vertices[i] is values[i].
  void add(int feature, const double* values, const std::vector<int>& vertices)
  {
    constexpr double tieTolerance = 1e-10;
    for (size_t i = 0; i < vertices.size(); ++i)
    {
      const int v = vertices[i];
      if (values[i] > this->LabelValue[v] + tieTolerance)
      {
        this->LabelValue[v] = values[i];
        this->Label[v] = feature;
      }
      this->Max[v] = std::max(this->Max[v], values[i]);
    }
  }

  /// Gives the feature vertices their features and returns labels and maxima.
  void finish(const FeatureSet& features, std::vector<int>& label, std::vector<double>& max)
  {
    std::vector<int> sharing(this->Label.size(), 0);
    for (const Feature& f : features.Features)
    {
      for (int v : f.Vertices)
      {
        ++sharing[v];
      }
    }
    for (size_t v = 0; v < this->Label.size(); ++v)
    {
      if (features.VertexFeature[v] >= 0)
      {
        this->Label[v] = features.VertexFeature[v];
        this->Max[v] = 1.0 / sharing[v];
      }
    }
    label.swap(this->Label);
    max.swap(this->Max);
  }

private:
  std::vector<int> Label;
  std::vector<double> Max;
  std::vector<double> LabelValue;
};

} // namespace tqm

#endif
