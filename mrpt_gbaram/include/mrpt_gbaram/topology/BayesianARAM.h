/* mrpt_gbaram — multi-channel Bayesian ARAM (paper §II.B, eqs. 7-18,
 * Algorithm 2): clusters inputs made of K channels (e.g. the pose from the
 * SSGA and the laser scan) into nodes (places). Each node holds one Gaussian
 * with a diagonal covariance per channel, a count N and a prior.
 *
 * One learn() call runs the three stages of the paper:
 *  1. competition (eqs. 7-12): per channel k the posterior P(w_jk | x_k) of
 *     every node, in the log domain (log-likelihood + log prior, normalized
 *     with log-sum-exp), then M_j = sum_k alpha_k P(w_jk | x_k) (eqs. 9-10)
 *     and J = argmax M_j (eq. 12);
 *  2. vigilance (eqs. 13-14): J passes when, for EVERY channel k,
 *     log det Sigma_Jk = sum_d log sigma2_Jdk <= log S_MAX,k. The covariance
 *     tested is the one J WOULD HAVE AFTER learning x (eq. 16 applied
 *     tentatively): "can this node take the input and stay within the
 *     allowed hypervolume". Testing the covariance before the update would
 *     let a node that passed once take any input however far (its
 *     covariance does not depend on x), so a far input could never make a
 *     new node. A failed J is removed from the competition for this input,
 *     the posteriors (eq. 10) are renormalized over the remaining nodes and
 *     the next winner is tried; if none passes, a new node is made
 *     (mu = x, sigma2 = sigma2_init per dimension, N = 1) and the caller
 *     links it to the previous winner (ARAMResult::previous_winner);
 *  3. learning (eqs. 15-18) of the winner that passed.
 *
 * Circular dimensions (angles in radians): the difference x - mu is wrapped
 * to (-pi, pi] in eqs. 8/11 and 16, and the mean update of eq. 15 is done
 * as mu + (wrapped difference)/(N+1), then wrapped.
 *
 * Variance floor: after eq. 16 every variance is clamped to at least
 * var_floor_ratio * sigma2_init,k of its channel (TARAMOptions), so
 * Sigma stays positive definite when the same value is seen repeatedly.
 *
 * The class knows nothing about what a channel means: adding a channel (a
 * camera descriptor, say) is one more ARAMChannelSpec in the options and one
 * more vector per input. No I/O here. */
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt_gbaram/topology/ChannelGaussian.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mrpt_gbaram
{
/** One input channel of the ARAM: a named fixed-length vector. */
struct ARAMChannelSpec
{
	std::string name;  //!< unique, used as key prefix in the INI file
	std::size_t dim = 0;  //!< length of the channel's vector
	double alpha = 0;  //!< influence factor alpha_k (eq. 9); sum over k = 1
	/** S_MAX,k of eq. 13: maximal hypervolume det(Sigma) (product of the
	 * variances, eq. 14) of a node in this channel. Compared in the log
	 * domain (log det <= log s_max). Must be > 0; +inf disables the test. */
	double s_max = 1.0;
	double sigma2_init = 0.01;	//!< variance per dimension of a new node
	/** Per dimension: true = an angle in radians, compared circularly.
	 * Empty = no circular dimension; otherwise exactly dim entries. */
	std::vector<bool> circular;

	bool operator==(const ARAMChannelSpec& o) const;
};

/** ARAM parameters. INI section [ARAM]. Channel keys are prefixed with the
 * channel name, e.g. `laser.alpha`. */
struct TARAMOptions : public mrpt::config::CLoadableOptions
{
	/** Largest channel length and channel count validate() accepts. */
	static constexpr std::size_t kMaxChannelDim = 1024;
	static constexpr std::size_t kMaxChannels = 16;
	/** No channels by default: the user of the ARAM lists them (the SLAM
	 * place layer starts from paperARAMOptions() of ARAMChannels.h, the
	 * paper's pose and laser channels). loadFromConfigFile() starts each
	 * channel from the one of the same name already here. */
	std::vector<ARAMChannelSpec> channels;
	/** P_init: prior weight of a new node, in units of inputs. The prior of
	 * node j is P(w_j) = w_j / sum_l w_l with w_j = N_j - 1 + prior_init
	 * (eq. 17); with the paper's P_init = 1, P(w_j) = N_j / sum_l N_l. */
	double prior_init = 1.0;
	/** Variance floor after eq. 16, relative to sigma2_init of the channel
	 * (floor_k = var_floor_ratio * sigma2_init,k). In (0, 1]. */
	double var_floor_ratio = 0.01;
	/** Not used by BayesianARAM: the range [m] that maps to 1 in the laser
	 * channel's encoding (encodeScan()); 0 = the scan's own maxRange. */
	double scan_max_range = 0;

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	/** Throws std::invalid_argument("[ARAM] key: why") naming the key of an
	 * out-of-range value. The channel weights are NOT normalized silently:
	 * |sum alpha_k - 1| > 1e-6 throws (key "alpha"). */
	void validate() const;
	/** Index of the channel named `name`, or nullopt. */
	std::optional<std::size_t> channelIndex(const std::string& name) const;
};

/** A node (place) of the ARAM. */
struct ARAMNode
{
	std::vector<ChannelGaussian> channels;	//!< one Gaussian per channel
	double N = 1;  //!< times chosen for learning, this node's creation included (eq. 18)
	double prior = 1;  //!< P(w_j) (eq. 17), kept normalized over all nodes

	bool operator==(const ARAMNode& o) const
	{
		return channels == o.channels && N == o.N && prior == o.prior;
	}
};

/** One input: one vector per channel, in the order of the options. */
using ARAMInput = std::vector<std::vector<double>>;

/** What learn() did with one input. */
struct ARAMResult
{
	std::size_t winner = 0;	 //!< node that learned the input, or the new node
	bool created = false;  //!< true if `winner` is a node made for this input
	/** Winner of the previous learn() call (nullopt on the first input, after
	 * clear() or setNodes()). The caller adds/updates the edge
	 * previous_winner -> winner when they differ (Algorithm 2). */
	std::optional<std::size_t> previous_winner;
	/** M_j (eq. 9) of every node that existed before this input, from the
	 * first round of the competition (all nodes in it). Empty for the first
	 * input. */
	std::vector<double> posterior;
	/** Nodes put through the vigilance test: those that failed plus the one
	 * that passed (0 for the first input; = number of nodes if all failed). */
	std::size_t tried = 0;
};

/** The competition of eqs. 7-12 over all nodes, without learning. */
struct ARAMCompetition
{
	/** log P(w_jk | x_k) (eq. 10, log domain): [channel k][node j]. Every
	 * channel's exp() sums to 1 over the nodes. */
	std::vector<std::vector<double>> log_posterior;
	std::vector<double> M;	//!< M_j = sum_k alpha_k P(w_jk | x_k) (eq. 9)
	std::size_t map = 0;  //!< argmax_j M_j (eq. 12); 0 when there are no nodes
};

class BayesianARAM
{
   public:
	/** No channels: learn() and compete() throw std::logic_error until
	 * setOptions() is called. */
	BayesianARAM() = default;
	/** Throws std::invalid_argument if the options do not validate. */
	explicit BayesianARAM(const TARAMOptions& o);

	/** Validates, sets the options and clears the nodes (their layout may
	 * no longer match the channels). */
	void setOptions(const TARAMOptions& o);
	const TARAMOptions& options() const { return opts_; }

	/** Algorithm 2 on one input: competition, vigilance search, learning or
	 * node creation. Throws std::invalid_argument if x does not match the
	 * channels (count, lengths) or holds a non-finite value, and
	 * std::logic_error if there are no channels. */
	ARAMResult learn(const ARAMInput& x);

	/** Place recognition: the MAP node (eq. 12) for x, no vigilance, no
	 * learning. Throws std::logic_error if there are no nodes. */
	std::size_t recognize(const ARAMInput& x) const;

	/** Eqs. 7-12 for x over all nodes (empty vectors if there are none). */
	ARAMCompetition compete(const ARAMInput& x) const;

	const std::vector<ARAMNode>& nodes() const { return nodes_; }
	std::size_t size() const { return nodes_.size(); }
	std::optional<std::size_t> previousWinner() const { return prev_; }

	/** Removes all nodes and forgets the previous winner. */
	void clear();

	/** Replaces the nodes (e.g. a map loaded from disk). Checks each node's
	 * layout against the channels (throws std::invalid_argument: channel
	 * count, lengths, variances > 0, N >= 1), wraps circular means and
	 * recomputes the priors from N (eq. 17). The previous winner is set to
	 * `previous` (e.g. the node the robot was last in), checked in range. */
	void setNodes(std::vector<ARAMNode> nodes, std::optional<std::size_t> previous = std::nullopt);

   private:
	/** Per channel, flat per-node caches for the hot loop (row j = node j). */
	struct ChannelCache
	{
		std::size_t dim = 0;
		std::vector<char> circ;	 //!< per dimension
		bool any_circ = false;
		double log_norm = 0;  //!< dim * log(2 pi)
		double log_s_max = 0;
		double floor = 0;  //!< variance floor of this channel
		std::vector<double> mean, var, inv_var;	 //!< n * dim
		std::vector<double> sum_log_var;  //!< n
	};

	void rebuildCaches();
	void appendNodeCache(const ARAMNode& n);
	void updateNodeCache(std::size_t j);
	void refreshPriors();
	void checkInput(const ARAMInput& x) const;
	/** lp[k][j] = log p(x_k | w_jk) + log P(w_j) (eqs. 8/11, 17) for every
	 * node j. */
	void computeLogTerms(const ARAMInput& x, std::vector<std::vector<double>>& lp) const;
	/** Eqs. 13-14, every channel, on node j's covariance after learning x. */
	bool passesVigilance(std::size_t j, const ARAMInput& x) const;
	/** Stage 2 from the MAP node J: the node that passes vigilance, or
	 * nullopt if none does; `tried` counts the nodes tested. */
	std::optional<std::size_t> vigilanceSearch(
		std::size_t J, const ARAMInput& x, std::size_t& tried);
	void learnNode(std::size_t J, const ARAMInput& x);	// eqs. 15-18
	std::size_t createNode(const ARAMInput& x);

	TARAMOptions opts_;
	std::vector<ARAMNode> nodes_;
	std::vector<ChannelCache> cache_;
	std::vector<double> log_w_;	 //!< log w_j (unnormalized prior), n
	double sum_w_ = 0;	//!< sum_j w_j
	std::optional<std::size_t> prev_;
	// scratch for learn()
	std::vector<char> pass_, active_;
	std::vector<double> M_;
	std::vector<std::vector<double>> lp_;
	std::vector<double> log_z_;	 //!< per channel normalizer
};

}  // namespace mrpt_gbaram
