#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <anchorlab/classification/classifier.hpp>

namespace anchorlab::classification {

/// A user's CNN through OpenCV `dnn`, as the paper's GoogLeNet: the masked patch, its
/// background filled with the mean colour, padded to a square, resized to the input size,
/// mean-subtracted and scaled into a blob; the network's output, through a softmax where it is
/// not a distribution already, is the distribution over the labels file's labels.
class DnnClassifier : public Classifier {
 public:
  struct Params {
    /// The network: ONNX (.onnx), Caffe (.caffemodel), TensorFlow (.pb), Darknet (.weights),
    /// or anything else cv::dnn::readNet reads.
    std::string model_path;
    /// Its text description where the format has one: Caffe .prototxt, Darknet .cfg,
    /// TensorFlow .pbtxt (optional). Empty: the file beside the model with the same stem and
    /// the format's extension, when it exists.
    std::string config_path;
    /// One label per line, in the order of the network's outputs (blank lines ignored). Empty:
    /// the model's path with its extension replaced by .labels, .names or .txt, the first that
    /// exists.
    std::string labels_path;
    /// The network's input, pixels.
    int input_width = 224;
    int input_height = 224;
    /// Subtracted from each pixel (0–255 units, B, G, R); also the colour the background
    /// outside the mask and the square's padding are filled with.
    cv::Scalar mean_bgr{0.0, 0.0, 0.0};
    /// Multiplies each value after the mean is subtracted (1/255 for inputs in [0, 1]).
    double scale = 1.0;
    /// The network takes R, G, B channel order.
    bool swap_rb = false;
    /// "auto" (a softmax unless the output is non-negative and sums to 1 already), "always"
    /// or "never".
    std::string softmax = "auto";
  };

  /// Loads the network and the labels and runs it once on a blank input to check that it
  /// answers one value per label. Throws InputError naming the file for a missing or corrupt
  /// model, config or labels file, a network OpenCV cannot run, or an output size other than
  /// the label count; std::invalid_argument for bad parameters.
  explicit DnnClassifier(Params params);
  ~DnnClassifier() override;

  ClassDistribution classify(const ClassifierInput& input) const override;
  const std::vector<std::string>& labels() const override { return labels_; }
  /// E.g. "DNN tiny.weights (2 labels, 8×8 input)".
  std::string describe() const override;

  const Params& params() const { return params_; }

  /// The blob the network sees for `input` (1 × 3 × height × width, CV_32F). For tests.
  cv::Mat blobOf(const ClassifierInput& input) const;

 private:
  std::vector<double> run(const cv::Mat& blob) const;

  Params params_;
  std::vector<std::string> labels_;
  // The cv::dnn::Net, kept out of this header. Its forward() is not const: one call at a time.
  struct Network;
  mutable std::mutex mutex_;
  std::unique_ptr<Network> network_;
};

/// The labels of a labels file: one per line, surrounding blanks trimmed, blank lines skipped.
/// Throws InputError naming the file when it is missing or holds no label.
std::vector<std::string> readLabelsFile(const std::string& path);

}  // namespace anchorlab::classification
