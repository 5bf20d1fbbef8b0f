#include "MaximumWeightMatching.h"

#include <algorithm>
#include <set>

namespace tqm
{

namespace
{
using Weight = std::int64_t;

// Vocabulary. An *endpoint* p is one end of edge p / 2: Endpoint[p] is its vertex, and p ^ 1 is the
// other end. Vertices are blossoms 0 .. n-1 (trivial); non-trivial blossoms are n .. 2n-1. A
// top-level blossom is labelled S (outer, even), T (inner, odd) or free while trees grow.
enum Label : int
{
  Free = 0,
  Outer = 1,
  Inner = 2,
  Visited = 4, // temporary mark of scanBlossom, added to Outer
};

class BlossomMatcher
{
public:
  BlossomMatcher(int n, const std::vector<WeightedEdge>& edges, bool maximumCardinality)
    : N(n)
    , Edges(edges)
    , MaximumCardinality(maximumCardinality)
  {
    const int m = static_cast<int>(edges.size());
    this->Endpoint.resize(2 * m);
    this->Incident.resize(n);
    for (int k = 0; k < m; ++k)
    {
      this->Endpoint[2 * k] = edges[k].U;
      this->Endpoint[2 * k + 1] = edges[k].V;
      this->Incident[edges[k].U].push_back(2 * k + 1); // remote endpoints
      this->Incident[edges[k].V].push_back(2 * k);
    }
    Weight heaviest = 0;
    for (const WeightedEdge& e : edges)
    {
      heaviest = std::max(heaviest, 2 * e.Weight);
    }
    this->Mate.assign(n, -1);
    this->LabelOf.assign(2 * n, Free);
    this->LabelEnd.assign(2 * n, -1);
    this->InBlossom.resize(n);
    for (int v = 0; v < n; ++v)
    {
      this->InBlossom[v] = v;
    }
    this->Parent.assign(2 * n, -1);
    this->Children.assign(2 * n, {});
    this->Base.assign(2 * n, -1);
    for (int v = 0; v < n; ++v)
    {
      this->Base[v] = v;
    }
    this->ChildEnds.assign(2 * n, {});
    this->BestEdge.assign(2 * n, -1);
    this->BestEdges.assign(2 * n, {});
    this->HasBestEdges.assign(2 * n, 0);
    for (int b = 2 * n - 1; b >= n; --b)
    {
      this->Unused.push_back(b);
    }
    this->Dual.assign(2 * n, 0);
    std::fill(this->Dual.begin(), this->Dual.begin() + n, heaviest);
    this->Allowed.assign(m, 0);
    this->BestTo.assign(2 * n, -1);
    this->InLabelled.assign(2 * n, 0);
    this->InFreeList.assign(n, 0);
  }

  std::vector<int> run()
  {
    for (int stage = 0; stage < this->N; ++stage)
    {
      if (!this->augmentOnce())
      {
        break;
      }
      // Outer blossoms whose dual reached zero are expanded between stages.
      const std::vector<int> active(this->Active.begin(), this->Active.end());
      for (int b : active)
      {
        if (this->Parent[b] < 0 && this->Base[b] >= 0 && this->LabelOf[b] == Outer &&
          this->Dual[b] == 0)
        {
          this->expand(b, true);
        }
      }
    }
    std::vector<int> partner(this->N, -1);
    for (int v = 0; v < this->N; ++v)
    {
      if (this->Mate[v] >= 0)
      {
        partner[v] = this->Endpoint[this->Mate[v]];
      }
    }
    return partner;
  }

private:
  /// 2 x the reduced cost of edge k: zero when it is tight.
  Weight slack(int k) const
  {
    const WeightedEdge& e = this->Edges[k];
    return this->Dual[e.U] + this->Dual[e.V] - 4 * e.Weight;
  }

  /// Calls f on every vertex inside blossom b (b itself when it is a vertex).
  template<typename Visit>
  void forEachLeaf(int b, const Visit& f) const
  {
    if (b < this->N)
    {
      f(b);
      return;
    }
    for (int c : this->Children[b])
    {
      this->forEachLeaf(c, f);
    }
  }

  /// Remembers that top-level blossom b got a label this stage: the dual updates and the searches
  /// for the next step visit only these, not every vertex.
  void markLabelled(int b)
  {
    if (!this->InLabelled[b])
    {
      this->InLabelled[b] = 1;
      this->Labelled.push_back(b);
    }
  }

  /// Index j of a child list of length L, counted cyclically (j may be negative).
  static int cyclic(int j, int L) { return ((j % L) + L) % L; }

  /// Labels the top-level blossom of v with t, reached through endpoint p; an inner blossom's mate
  /// becomes outer.
  void assignLabel(int v, int t, int p)
  {
    const int b = this->InBlossom[v];
    this->LabelOf[v] = this->LabelOf[b] = t;
    this->LabelEnd[v] = this->LabelEnd[b] = p;
    this->markLabelled(b);
    this->BestEdge[v] = this->BestEdge[b] = -1;
    if (t == Outer)
    {
      this->forEachLeaf(b, [this](int leaf) { this->Queue.push_back(leaf); });
    }
    else
    {
      const int base = this->Base[b];
      this->assignLabel(this->Endpoint[this->Mate[base]], Outer, this->Mate[base] ^ 1);
    }
  }

  /// Walks up the trees of v and w: the base of the new blossom where they meet, or -1 when they
  /// are different trees (an augmenting path).
  int scanBlossom(int v, int w)
  {
    std::vector<int> path;
    int base = -1;
    while (v >= 0 || w >= 0)
    {
      int b = this->InBlossom[v];
      if (this->LabelOf[b] & Visited)
      {
        base = this->Base[b];
        break;
      }
      path.push_back(b);
      this->LabelOf[b] = Outer | Visited;
      if (this->LabelEnd[b] < 0)
      {
        v = -1; // the root of its tree
      }
      else
      {
        v = this->Endpoint[this->LabelEnd[b]];
        b = this->InBlossom[v]; // inner
        v = this->Endpoint[this->LabelEnd[b]];
      }
      if (w >= 0)
      {
        std::swap(v, w);
      }
    }
    for (int b : path)
    {
      this->LabelOf[b] = Outer;
    }
    return base;
  }

  /// Shrinks the odd cycle closed by edge k, through the blossom of `base`, into a new blossom.
  void addBlossom(int base, int k)
  {
    int v = this->Edges[k].U, w = this->Edges[k].V;
    const int bb = this->InBlossom[base];
    int bv = this->InBlossom[v], bw = this->InBlossom[w];
    const int b = this->Unused.back();
    this->Unused.pop_back();
    this->Active.insert(b);
    this->Base[b] = base;
    this->Parent[b] = -1;
    this->Parent[bb] = b;
    std::vector<int>& path = this->Children[b];
    std::vector<int>& ends = this->ChildEnds[b];
    path.clear();
    ends.clear();
    while (bv != bb)
    {
      this->Parent[bv] = b;
      path.push_back(bv);
      ends.push_back(this->LabelEnd[bv]);
      v = this->Endpoint[this->LabelEnd[bv]];
      bv = this->InBlossom[v];
    }
    path.push_back(bb);
    std::reverse(path.begin(), path.end());
    std::reverse(ends.begin(), ends.end());
    ends.push_back(2 * k);
    while (bw != bb)
    {
      this->Parent[bw] = b;
      path.push_back(bw);
      ends.push_back(this->LabelEnd[bw] ^ 1);
      w = this->Endpoint[this->LabelEnd[bw]];
      bw = this->InBlossom[w];
    }
    this->LabelOf[b] = Outer;
    this->LabelEnd[b] = this->LabelEnd[bb];
    this->Dual[b] = 0;
    this->markLabelled(b);
    this->forEachLeaf(b,
      [this, b](int leaf)
      {
        if (this->LabelOf[this->InBlossom[leaf]] == Inner)
        {
          this->Queue.push_back(leaf); // inner vertices become outer
        }
        this->InBlossom[leaf] = b;
      });
    // The least-slack edges from the new blossom to every other outer blossom.
    std::vector<int>& bestTo = this->BestTo; // all -1 between calls
    std::vector<int> touched;
    for (int child : path)
    {
      const auto consider = [&](int e)
      {
        int j = this->Edges[e].V;
        if (this->InBlossom[j] == b)
        {
          j = this->Edges[e].U;
        }
        const int bj = this->InBlossom[j];
        if (bj != b && this->LabelOf[bj] == Outer &&
          (bestTo[bj] < 0 || this->slack(e) < this->slack(bestTo[bj])))
        {
          if (bestTo[bj] < 0)
          {
            touched.push_back(bj);
          }
          bestTo[bj] = e;
        }
      };
      if (this->HasBestEdges[child])
      {
        for (int e : this->BestEdges[child])
        {
          consider(e);
        }
      }
      else
      {
        this->forEachLeaf(child,
          [&](int leaf)
          {
            for (int p : this->Incident[leaf])
            {
              consider(p / 2);
            }
          });
      }
      this->BestEdges[child].clear();
      this->HasBestEdges[child] = 0;
      this->BestEdge[child] = -1;
    }
    this->BestEdges[b].clear();
    std::sort(touched.begin(), touched.end());
    for (int bj : touched)
    {
      this->BestEdges[b].push_back(bestTo[bj]);
      bestTo[bj] = -1;
    }
    this->HasBestEdges[b] = 1;
    this->BestEdge[b] = -1;
    for (int e : this->BestEdges[b])
    {
      if (this->BestEdge[b] < 0 || this->slack(e) < this->slack(this->BestEdge[b]))
      {
        this->BestEdge[b] = e;
      }
    }
  }

  /// Undoes blossom b: its children become top-level again. Inside a stage an inner blossom's
  /// children are relabelled along the even path from its entry to its base.
  void expand(int b, bool endOfStage)
  {
    for (int s : this->Children[b])
    {
      this->Parent[s] = -1;
      if (s < this->N)
      {
        this->InBlossom[s] = s;
      }
      else if (endOfStage && this->Dual[s] == 0)
      {
        this->expand(s, endOfStage);
      }
      else
      {
        this->forEachLeaf(s, [this, s](int leaf) { this->InBlossom[leaf] = s; });
      }
    }
    if (!endOfStage && this->LabelOf[b] == Inner)
    {
      const std::vector<int>& children = this->Children[b];
      const std::vector<int>& ends = this->ChildEnds[b];
      const int L = static_cast<int>(children.size());
      const int entry = this->InBlossom[this->Endpoint[this->LabelEnd[b] ^ 1]];
      int j =
        static_cast<int>(std::find(children.begin(), children.end(), entry) - children.begin());
      int step, trick;
      if (j & 1)
      {
        j -= L; // go forward, wrapping around
        step = 1;
        trick = 0;
      }
      else
      {
        step = -1; // go backward
        trick = 1;
      }
      int p = this->LabelEnd[b];
      while (j != 0)
      {
        // Relabel the inner child, then the outer one behind it.
        this->LabelOf[this->Endpoint[p ^ 1]] = Free;
        this->LabelOf[this->Endpoint[ends[cyclic(j - trick, L)] ^ trick ^ 1]] = Free;
        this->assignLabel(this->Endpoint[p ^ 1], Inner, p);
        this->Allowed[ends[cyclic(j - trick, L)] / 2] = 1;
        j += step;
        p = ends[cyclic(j - trick, L)] ^ trick;
        this->Allowed[p / 2] = 1;
        j += step;
      }
      // The child at the base becomes inner, without labelling its mate.
      int bv = children[cyclic(j, L)];
      this->LabelOf[this->Endpoint[p ^ 1]] = this->LabelOf[bv] = Inner;
      this->LabelEnd[this->Endpoint[p ^ 1]] = this->LabelEnd[bv] = p;
      this->markLabelled(bv);
      this->BestEdge[bv] = -1;
      j += step;
      // The other children: those reached from outside stay reachable.
      while (children[cyclic(j, L)] != entry)
      {
        bv = children[cyclic(j, L)];
        if (this->LabelOf[bv] == Outer)
        {
          j += step;
          continue;
        }
        int reached = -1;
        this->forEachLeaf(bv,
          [this, &reached](int leaf)
          {
            if (reached < 0 && this->LabelOf[leaf] != Free)
            {
              reached = leaf;
            }
          });
        if (reached >= 0)
        {
          this->LabelOf[reached] = Free;
          this->LabelOf[this->Endpoint[this->Mate[this->Base[bv]]]] = Free;
          this->assignLabel(reached, Inner, this->LabelEnd[reached]);
        }
        j += step;
      }
    }
    this->LabelOf[b] = Free;
    this->LabelEnd[b] = -1;
    this->Children[b].clear();
    this->ChildEnds[b].clear();
    this->Base[b] = -1;
    this->BestEdges[b].clear();
    this->HasBestEdges[b] = 0;
    this->BestEdge[b] = -1;
    this->Unused.push_back(b);
    this->Active.erase(b);
  }

  /// Swaps matched and unmatched edges on the even path from v to the base of blossom b, and
  /// rotates b so that v's child is its new base.
  void augmentBlossom(int b, int v)
  {
    int t = v;
    while (this->Parent[t] != b)
    {
      t = this->Parent[t];
    }
    if (t >= this->N)
    {
      this->augmentBlossom(t, v);
    }
    std::vector<int>& children = this->Children[b];
    std::vector<int>& ends = this->ChildEnds[b];
    const int L = static_cast<int>(children.size());
    const int i =
      static_cast<int>(std::find(children.begin(), children.end(), t) - children.begin());
    int j = i, step, trick;
    if (i & 1)
    {
      j -= L;
      step = 1;
      trick = 0;
    }
    else
    {
      step = -1;
      trick = 1;
    }
    while (j != 0)
    {
      j += step;
      t = children[cyclic(j, L)];
      const int p = ends[cyclic(j - trick, L)] ^ trick;
      if (t >= this->N)
      {
        this->augmentBlossom(t, this->Endpoint[p]);
      }
      j += step;
      t = children[cyclic(j, L)];
      if (t >= this->N)
      {
        this->augmentBlossom(t, this->Endpoint[p ^ 1]);
      }
      this->Mate[this->Endpoint[p]] = p ^ 1;
      this->Mate[this->Endpoint[p ^ 1]] = p;
    }
    std::rotate(children.begin(), children.begin() + i, children.end());
    std::rotate(ends.begin(), ends.begin() + i, ends.end());
    this->Base[b] = this->Base[children[0]];
  }

  /// Augments along the path through edge k between two trees.
  void augmentMatching(int k)
  {
    const int ends[2][2] = { { this->Edges[k].U, 2 * k + 1 }, { this->Edges[k].V, 2 * k } };
    for (const auto& start : ends)
    {
      int s = start[0], p = start[1];
      for (;;)
      {
        const int bs = this->InBlossom[s];
        if (bs >= this->N)
        {
          this->augmentBlossom(bs, s);
        }
        this->Mate[s] = p;
        if (this->LabelEnd[bs] < 0)
        {
          break; // the root of the tree
        }
        const int t = this->Endpoint[this->LabelEnd[bs]];
        const int bt = this->InBlossom[t];
        s = this->Endpoint[this->LabelEnd[bt]];
        const int j = this->Endpoint[this->LabelEnd[bt] ^ 1];
        if (bt >= this->N)
        {
          this->augmentBlossom(bt, j);
        }
        this->Mate[j] = this->LabelEnd[bt];
        p = this->LabelEnd[bt] ^ 1;
      }
    }
  }

  /// One stage: grows trees from every unmatched vertex until an augmentation (true) or proof
  /// that none improves the objective (false).
  bool augmentOnce()
  {
    const int n = this->N;
    std::fill(this->LabelOf.begin(), this->LabelOf.end(), Free);
    std::fill(this->BestEdge.begin(), this->BestEdge.end(), -1);
    for (int b : this->Active)
    {
      this->BestEdges[b].clear();
      this->HasBestEdges[b] = 0;
    }
    std::fill(this->Allowed.begin(), this->Allowed.end(), 0);
    this->Queue.clear();
    for (int b : this->Labelled)
    {
      this->InLabelled[b] = 0;
    }
    this->Labelled.clear();
    for (int v : this->FreeWithBestEdge)
    {
      this->InFreeList[v] = 0;
    }
    this->FreeWithBestEdge.clear();
    int root = -1; // an unmatched vertex: all of them have the smallest vertex dual
    for (int v = 0; v < n; ++v)
    {
      if (this->Mate[v] < 0 && this->LabelOf[this->InBlossom[v]] == Free)
      {
        this->assignLabel(v, Outer, -1);
        root = v;
      }
    }
    if (root < 0)
    {
      return false; // perfect: nothing left to augment
    }
    for (;;)
    {
      while (!this->Queue.empty())
      {
        const int v = this->Queue.back();
        this->Queue.pop_back();
        for (int p : this->Incident[v])
        {
          const int k = p / 2, w = this->Endpoint[p];
          if (this->InBlossom[v] == this->InBlossom[w])
          {
            continue;
          }
          Weight kslack = 0;
          if (!this->Allowed[k])
          {
            kslack = this->slack(k);
            this->Allowed[k] = kslack <= 0;
          }
          const int bw = this->InBlossom[w];
          if (this->Allowed[k])
          {
            if (this->LabelOf[bw] == Free)
            {
              this->assignLabel(w, Inner, p ^ 1);
            }
            else if (this->LabelOf[bw] == Outer)
            {
              const int base = this->scanBlossom(v, w);
              if (base >= 0)
              {
                this->addBlossom(base, k);
              }
              else
              {
                this->augmentMatching(k);
                return true;
              }
            }
            else if (this->LabelOf[w] == Free)
            {
              // w is in an inner blossom but not reached yet: remember how, for its expansion.
              this->LabelOf[w] = Inner;
              this->LabelEnd[w] = p ^ 1;
            }
          }
          else if (this->LabelOf[bw] == Outer)
          {
            const int bv = this->InBlossom[v];
            if (this->BestEdge[bv] < 0 || kslack < this->slack(this->BestEdge[bv]))
            {
              this->BestEdge[bv] = k;
            }
          }
          else if (this->LabelOf[w] == Free)
          {
            if (this->BestEdge[w] < 0 || kslack < this->slack(this->BestEdge[w]))
            {
              this->BestEdge[w] = k;
            }
            if (!this->InFreeList[w])
            {
              this->InFreeList[w] = 1;
              this->FreeWithBestEdge.push_back(w);
            }
          }
        }
      }

      // No tight edge left to follow: change the duals by the largest step that keeps them
      // feasible, of one of four kinds.
      int kind = -1, edge = -1, blossom = -1;
      Weight delta = 0;
      if (!this->MaximumCardinality)
      {
        kind = 1; // a vertex dual reaches zero: no augmentation can gain weight
        delta = this->Dual[root];
      }
      for (int v : this->FreeWithBestEdge)
      {
        if (this->LabelOf[this->InBlossom[v]] == Free && this->BestEdge[v] >= 0)
        {
          const Weight d = this->slack(this->BestEdge[v]);
          if (kind < 0 || d < delta)
          {
            delta = d;
            kind = 2; // an edge from a tree to a free vertex becomes tight
            edge = this->BestEdge[v];
          }
        }
      }
      for (int b : this->Labelled)
      {
        if (this->Parent[b] >= 0 || this->Base[b] < 0)
        {
          continue; // inside another blossom now, or expanded
        }
        if (this->LabelOf[b] == Outer && this->BestEdge[b] >= 0)
        {
          const Weight d = this->slack(this->BestEdge[b]) / 2;
          if (kind < 0 || d < delta)
          {
            delta = d;
            kind = 3; // an edge between two outer blossoms becomes tight
            edge = this->BestEdge[b];
          }
        }
        else if (b >= n && this->LabelOf[b] == Inner && (kind < 0 || this->Dual[b] < delta))
        {
          delta = this->Dual[b];
          kind = 4; // an inner blossom's dual reaches zero: expand it
          blossom = b;
        }
      }
      if (kind < 0)
      {
        // Maximum cardinality reached: no further augmenting path exists.
        kind = 1;
        delta = std::max<Weight>(0, *std::min_element(this->Dual.begin(), this->Dual.begin() + n));
      }
      for (int b : this->Labelled)
      {
        if (this->Parent[b] >= 0 || this->Base[b] < 0 || this->LabelOf[b] == Free)
        {
          continue;
        }
        const Weight step = this->LabelOf[b] == Outer ? -delta : delta;
        this->forEachLeaf(b, [this, step](int v) { this->Dual[v] += step; });
        if (b >= n)
        {
          this->Dual[b] -= step;
        }
      }
      if (kind == 1)
      {
        return false;
      }
      if (kind == 4)
      {
        this->expand(blossom, false);
        continue;
      }
      this->Allowed[edge] = 1;
      int i = this->Edges[edge].U;
      if (kind == 2 && this->LabelOf[this->InBlossom[i]] == Free)
      {
        i = this->Edges[edge].V;
      }
      this->Queue.push_back(i);
    }
  }

  const int N;
  const std::vector<WeightedEdge>& Edges;
  const bool MaximumCardinality;
  std::vector<int> Endpoint;
  std::vector<std::vector<int>> Incident; ///< per vertex, the remote endpoints of its edges
  std::vector<int> Mate;                  ///< per vertex, the remote endpoint of its matched edge
  std::vector<int> LabelOf, LabelEnd, InBlossom, Parent, Base, BestEdge;
  std::vector<std::vector<int>> Children, ChildEnds, BestEdges;
  std::vector<char> HasBestEdges, Allowed;
  std::vector<int> Unused, Queue, BestTo;
  std::set<int> Active; ///< non-trivial blossoms in use, so loops over blossoms skip the unused
  std::vector<int> Labelled, FreeWithBestEdge; ///< of this stage
  std::vector<char> InLabelled, InFreeList;
  std::vector<Weight> Dual;
};
} // namespace

std::vector<int> maximumWeightMatching(int vertexCount,
  const std::vector<WeightedEdge>& edges,
  MatchingObjective objective)
{
  if (vertexCount <= 0)
  {
    return {};
  }
  BlossomMatcher matcher(
    vertexCount, edges, objective == MatchingObjective::MaximumWeightMaximumCardinality);
  return matcher.run();
}

} // namespace tqm
