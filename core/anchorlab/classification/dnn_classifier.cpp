#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <stdexcept>

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include <anchorlab/classification/dnn_classifier.hpp>
#include <anchorlab/common/error.hpp>

namespace anchorlab::classification {

struct DnnClassifier::Network {
  cv::dnn::Net net;
};

namespace {

namespace fs = std::filesystem;

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) {
    return {};
  }
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

// The first of `extensions` that, put in place of the model's extension, names a file.
std::string besideModel(const std::string& model, const std::vector<const char*>& extensions) {
  for (const char* extension : extensions) {
    const fs::path candidate = fs::path(model).replace_extension(extension);
    if (fs::is_regular_file(candidate)) {
      return candidate.string();
    }
  }
  return {};
}

std::string configBeside(const std::string& model) {
  const std::string extension = fs::path(model).extension().string();
  if (extension == ".weights") {
    return besideModel(model, {".cfg"});
  }
  if (extension == ".caffemodel") {
    return besideModel(model, {".prototxt"});
  }
  return {};
}

// OpenCV reads a Darknet .weights file without checking that it holds every weight the .cfg
// asks for (a short file leaves the rest undefined), so compare its size with the layers'.
void checkDarknetWeights(const std::string& path, cv::dnn::Net& net) {
  std::ifstream in(path, std::ios::binary);
  std::int32_t version[3] = {0, 0, 0};
  in.read(reinterpret_cast<char*>(version), sizeof version);
  const bool long_seen =
      version[0] * 10 + version[1] >= 2 && version[0] < 1000 && version[1] < 1000;
  std::uintmax_t expected = sizeof version + (long_seen ? 8 : 4);
  for (const std::string& name : net.getLayerNames()) {
    for (const cv::Mat& blob : net.getLayer(net.getLayerId(name))->blobs) {
      expected += blob.total() * sizeof(float);
    }
  }
  const std::uintmax_t size = fs::file_size(path);
  if (size < expected) {
    throw InputError(path + ": truncated Darknet weights: " + std::to_string(size) +
                     " bytes, the .cfg's layers need " + std::to_string(expected));
  }
}

}  // namespace

std::vector<std::string> readLabelsFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(path + ": cannot open labels file");
  }
  std::vector<std::string> labels;
  std::string line;
  while (std::getline(in, line)) {
    if (const std::string label = trim(line); !label.empty()) {
      labels.push_back(label);
    }
  }
  if (labels.empty()) {
    throw InputError(path + ": labels file holds no label");
  }
  return labels;
}

DnnClassifier::DnnClassifier(Params params)
    : params_(std::move(params)), network_(std::make_unique<Network>()) {
  if (params_.input_width < 1 || params_.input_height < 1) {
    throw std::invalid_argument("DNN input size must be at least 1 × 1 pixels");
  }
  if (params_.softmax != "auto" && params_.softmax != "always" && params_.softmax != "never") {
    throw std::invalid_argument("DNN softmax must be auto, always or never");
  }
  const std::string& model = params_.model_path;
  if (!fs::is_regular_file(model)) {
    throw InputError(model + ": no such DNN model file");
  }
  if (params_.config_path.empty()) {
    params_.config_path = configBeside(model);
  } else if (!fs::is_regular_file(params_.config_path)) {
    throw InputError(params_.config_path + ": no such DNN config file");
  }
  if (fs::path(model).extension() == ".weights" && params_.config_path.empty()) {
    throw InputError(model + ": a Darknet model needs its .cfg beside it (" +
                     fs::path(model).replace_extension(".cfg").string() + ")");
  }
  if (params_.labels_path.empty()) {
    params_.labels_path = besideModel(model, {".labels", ".names", ".txt"});
    if (params_.labels_path.empty()) {
      throw InputError(model + ": no labels file given and none beside it (.labels, .names, .txt)");
    }
  }
  labels_ = readLabelsFile(params_.labels_path);
  try {
    network_->net = cv::dnn::readNet(model, params_.config_path);
  } catch (const cv::Exception& e) {
    throw InputError(model + ": cannot load DNN model (" + trim(e.err) + ")");
  }
  if (network_->net.empty()) {
    throw InputError(model + ": cannot load DNN model (OpenCV read no layers)");
  }
  if (fs::path(model).extension() == ".weights") {
    checkDarknetWeights(model, network_->net);
  }
  network_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  network_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  // One forward pass now, so a model that cannot run or does not fit the labels is a load
  // error with the file's name, not a failure on every frame.
  std::vector<double> output;
  try {
    const int shape[] = {1, 3, params_.input_height, params_.input_width};
    output = run(cv::Mat(4, shape, CV_32F, cv::Scalar(0)));
  } catch (const cv::Exception& e) {
    throw InputError(model + ": DNN model does not run on a " +
                     std::to_string(params_.input_width) + "×" +
                     std::to_string(params_.input_height) + " input (" + trim(e.err) + ")");
  }
  if (output.size() != labels_.size()) {
    throw InputError(model + ": network answers " + std::to_string(output.size()) +
                     " classes but " + params_.labels_path + " has " +
                     std::to_string(labels_.size()) + " labels");
  }
}

DnnClassifier::~DnnClassifier() = default;

std::vector<double> DnnClassifier::run(const cv::Mat& blob) const {
  cv::Mat output;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    network_->net.setInput(blob);
    output = network_->net.forward().clone();
  }
  const cv::Mat flat = output.reshape(1, 1);
  std::vector<double> values(static_cast<std::size_t>(flat.total()));
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = flat.at<float>(0, static_cast<int>(i));
  }
  return values;
}

cv::Mat DnnClassifier::blobOf(const ClassifierInput& input) const {
  if (input.bgr_patch.empty() || input.bgr_patch.type() != CV_8UC3 ||
      input.mask_patch.type() != CV_8UC1 || input.mask_patch.size() != input.bgr_patch.size()) {
    throw std::runtime_error("DNN classifier needs a CV_8UC3 patch and a CV_8UC1 mask of its size");
  }
  // The background and the padding take the mean, so they are 0 once the mean is subtracted.
  const cv::Scalar fill = params_.mean_bgr;
  const int side = std::max(input.bgr_patch.cols, input.bgr_patch.rows);
  cv::Mat square(side, side, CV_8UC3, fill);
  const cv::Rect inner((side - input.bgr_patch.cols) / 2, (side - input.bgr_patch.rows) / 2,
                       input.bgr_patch.cols, input.bgr_patch.rows);
  input.bgr_patch.copyTo(square(inner), input.mask_patch);
  const cv::Scalar mean = params_.swap_rb ? cv::Scalar(fill[2], fill[1], fill[0])
                                          : cv::Scalar(fill[0], fill[1], fill[2]);
  return cv::dnn::blobFromImage(square, params_.scale,
                                cv::Size(params_.input_width, params_.input_height), mean,
                                params_.swap_rb, false, CV_32F);
}

ClassDistribution DnnClassifier::classify(const ClassifierInput& input) const {
  std::vector<double> values;
  try {
    values = run(blobOf(input));
  } catch (const cv::Exception& e) {
    throw std::runtime_error(params_.model_path + ": DNN forward pass failed (" + trim(e.err) +
                             ")");
  }
  if (values.size() != labels_.size()) {
    throw std::runtime_error(params_.model_path + ": network answered " +
                             std::to_string(values.size()) + " values for " +
                             std::to_string(labels_.size()) + " labels");
  }
  const double sum = std::accumulate(values.begin(), values.end(), 0.0);
  const bool distribution =
      std::all_of(values.begin(), values.end(), [](double v) { return v >= 0.0; }) &&
      std::abs(sum - 1.0) < 1e-3;
  if (params_.softmax == "always" || (params_.softmax == "auto" && !distribution)) {
    const double top = *std::max_element(values.begin(), values.end());
    double total = 0.0;
    for (double& v : values) {
      v = std::exp(v - top);
      total += v;
    }
    for (double& v : values) {
      v /= total;
    }
  }
  ClassDistribution result;
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::runtime_error(params_.model_path + ": network answered a non-finite value");
    }
    result[labels_[i]] += values[i];
  }
  return result;
}

std::string DnnClassifier::describe() const {
  return "DNN " + params_.model_path + " (" + std::to_string(labels_.size()) + " labels, " +
         std::to_string(params_.input_width) + "×" + std::to_string(params_.input_height) +
         " input)";
}

}  // namespace anchorlab::classification
