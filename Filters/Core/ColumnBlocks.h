// ColumnBlocks: a dense matrix that grows by blocks of columns, each block's entries stored on
// their own and never copied.
//
// IncrementalHarmonicDecomposition adds a round's sites as columns of two #free-row matrices.
// Grown in one piece (room doubled when full), each growth copied the columns held into a larger
// matrix, both alive during the copy: fertility Loop-subdivided 3 times (288K vertices) with its
// 24 sites, 150 added in 16 rounds, peaked at 2.32 GB in stage 2, the copies and their page
// faults 8 % of its time. Here a round's columns are one more block, products run block by
// block, and that case peaks at 1.70 GB, its harmonic rounds 13.4 and 10.4 -> 10.1 and 7.7 s
// (two runs interleaved with the old build).
#ifndef tqm_ColumnBlocks_h
#define tqm_ColumnBlocks_h

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace tqm
{

class ColumnBlocks
{
public:
  Eigen::Index rows() const { return this->Blocks.empty() ? 0 : this->Blocks.front().rows(); }
  Eigen::Index cols() const { return static_cast<Eigen::Index>(this->BlockOf.size()); }

  void clear()
  {
    this->Blocks.clear();
    this->Offsets.clear();
    this->BlockOf.clear();
  }

  /// Appends `block`'s columns after the others; its rows must be rows() unless this is empty
  /// (not checked: the callers' blocks all have one row per free vertex).
  void append(Eigen::MatrixXd&& block)
  {
    this->Offsets.push_back(this->cols());
    this->BlockOf.insert(this->BlockOf.end(), block.cols(), static_cast<int>(this->Blocks.size()));
    this->Blocks.push_back(std::move(block));
  }

  double operator()(Eigen::Index i, Eigen::Index c) const
  {
    const int b = this->BlockOf[c];
    return this->Blocks[b](i, c - this->Offsets[b]);
  }

  /// The block appended last; the matrix must not be empty. The reference lasts until the next
  /// append().
  const Eigen::MatrixXd& lastBlock() const { return this->Blocks.back(); }

  /// Column c's entries, contiguous.
  const double* column(Eigen::Index c) const
  {
    const int b = this->BlockOf[c];
    return this->Blocks[b].col(c - this->Offsets[b]).data();
  }

  /// Row i (all columns).
  Eigen::RowVectorXd row(Eigen::Index i) const
  {
    Eigen::RowVectorXd r(this->cols());
    this->forEachBlock([&](const Eigen::MatrixXd& B, Eigen::Index offset)
      { r.segment(offset, B.cols()) = B.row(i); });
    return r;
  }

  /// X -= this * R, R of cols() rows.
  template<typename Matrix>
  void subtractProductFrom(Eigen::MatrixXd& X, const Matrix& R) const
  {
    this->forEachBlock([&](const Eigen::MatrixXd& B, Eigen::Index offset)
      { X.noalias() -= B * R.middleRows(offset, B.cols()); });
  }

  /// this -= L * R, R of cols() columns.
  template<typename Matrix>
  void subtract(const Eigen::MatrixXd& L, const Matrix& R)
  {
    for (size_t b = 0; b < this->Blocks.size(); ++b)
    {
      Eigen::MatrixXd& B = this->Blocks[b];
      B.noalias() -= L * R.middleCols(this->Offsets[b], B.cols());
    }
  }

  /// f(block, its first column), block by block.
  template<typename F>
  void forEachBlock(F&& f) const
  {
    for (size_t b = 0; b < this->Blocks.size(); ++b)
    {
      f(this->Blocks[b], this->Offsets[b]);
    }
  }

private:
  std::vector<Eigen::MatrixXd> Blocks;
  std::vector<Eigen::Index> Offsets; ///< each block's first column
  std::vector<int> BlockOf;          ///< each column's block
};

} // namespace tqm

#endif
