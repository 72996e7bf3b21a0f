#include <gbaram_apps/bench/BenchPlots.h>
#include <gbaram_apps/run/Percentile.h>
#include <mrpt_gbaram/eval/MapPicture.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gbaram_apps
{
using mrpt::img::TColor;

namespace
{
const TColor kBlack(0, 0, 0), kGrey(200, 200, 200), kWhite(255, 255, 255);
constexpr int kLine = 16;  // legend line height, px (font 9x15)

void legend(mrpt::img::CImage& img, const std::vector<std::string>& labels, int x, int y)
{
	std::size_t w = 0;
	for (const auto& l : labels) w = std::max(w, l.size());
	img.filledRectangle(
		x, y, x + 34 + 9 * static_cast<int>(w), y + 6 + kLine * static_cast<int>(labels.size()),
		kWhite);
	for (std::size_t i = 0; i < labels.size(); i++)
	{
		const int ly = y + 4 + kLine * static_cast<int>(i);
		img.line(x + 4, ly + 7, x + 26, ly + 7, benchColor(i), 3);
		img.textOut(x + 30, ly, labels[i], kBlack);
	}
}
}  // namespace

TColor benchColor(std::size_t i)
{
	static const TColor palette[] = {{230, 25, 75},	 {0, 130, 200},	 {60, 180, 75},	 {245, 130, 48},
									 {145, 30, 180}, {70, 200, 200}, {240, 50, 230}, {128, 128, 0}};
	return palette[i % (sizeof(palette) / sizeof(palette[0]))];
}

mrpt::img::CImage trajectoriesImage(
	const mrpt::maps::COccupancyGridMap2D& grid, const std::vector<LabelledTrajectory>& runs,
	const std::string& title)
{
	std::vector<mrpt::math::TPoint2D> extent;
	for (const auto& r : runs)
	{
		const auto pts = mrpt_gbaram::MapPicture::pointsOf(r.trajectory);
		extent.insert(extent.end(), pts.begin(), pts.end());
	}
	mrpt_gbaram::MapPictureOptions o;
	o.title = title;
	mrpt_gbaram::MapPicture pic(grid, extent, o);
	for (std::size_t i = 0; i < runs.size(); i++)
		pic.drawPath(runs[i].trajectory, benchColor(i), runs[i].label, 2);
	for (const auto& r : runs)
		if (!r.trajectory.empty())
		{
			pic.drawStart(r.trajectory.front().pose);
			break;
		}
	return pic.image();
}

namespace
{
/** The error plot's frame [px]: size and margins. */
constexpr int W = 960, H = 540, L = 70, R = 20, T = 30, B = 50;

/** Each series smoothed with a running median of `window` relations
 * (errors >= 1e-4 m, for the log scale), and the ranges of time and error. */
struct SmoothedSeries
{
	std::vector<std::vector<std::pair<double, double>>> points;
	double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
	double e0 = t0, e1 = -t0;

	SmoothedSeries(const std::vector<ErrorSeries>& series, std::size_t window)
		: points(series.size())
	{
		for (std::size_t k = 0; k < series.size(); k++)
		{
			const auto& s = series[k].t_err;
			for (std::size_t i = 0; i < s.size(); i++)
			{
				const std::size_t a = i >= window / 2 ? i - window / 2 : 0;
				const std::size_t b = std::min(s.size(), a + window);
				std::vector<double> w;
				for (std::size_t j = a; j < b; j++) w.push_back(s[j].second);
				const double e = std::max(percentile(w, 0.5), 1e-4);
				points[k].push_back({s[i].first, e});
				t0 = std::min(t0, s[i].first);
				t1 = std::max(t1, s[i].first);
				e0 = std::min(e0, e);
				e1 = std::max(e1, e);
			}
		}
		if (!(t1 > t0)) t0 = 0, t1 = 1;
		if (!(e1 >= e0)) e0 = 0.01, e1 = 1;
	}
};

/** Pixel coordinates of the plot: time linear, error by whole decades
 * d0 .. d1 on a log scale. */
struct PlotAxes
{
	double t0, t1, d0, d1;

	explicit PlotAxes(const SmoothedSeries& s)
		: t0(s.t0),
		  t1(s.t1),
		  d0(std::floor(std::log10(s.e0))),
		  d1(std::max(d0 + 1, std::ceil(std::log10(s.e1))))
	{
	}
	int x(double t) const { return L + static_cast<int>((t - t0) / (t1 - t0) * (W - L - R)); }
	int y(double e) const
	{
		return H - B - static_cast<int>((std::log10(e) - d0) / (d1 - d0) * (H - T - B));
	}
};

/** Axes, decades, time ticks and the titles. */
void drawFrame(mrpt::img::CImage& img, const PlotAxes& ax, const std::string& title)
{
	char buf[64];
	for (double d = ax.d0; d <= ax.d1 + 1e-9; d += 1)
	{
		const int y = ax.y(std::pow(10.0, d));
		img.line(L, y, W - R, y, kGrey);
		std::snprintf(buf, sizeof(buf), "%g", std::pow(10.0, d));
		img.textOut(4, y - 7, buf, kBlack);
	}
	// Time ticks 1, 2 or 5 x 10^k apart, at most 8 of them.
	const double span = ax.t1 - ax.t0;
	double step = std::pow(10.0, std::floor(std::log10(span / 8)));
	for (double m : {1.0, 2.0, 5.0, 10.0})
		if (span / (m * step) <= 8)
		{
			step *= m;
			break;
		}
	for (double dt = 0; dt <= span; dt += step)
	{
		const int x = ax.x(ax.t0 + dt);
		img.line(x, H - B, x, H - B + 5, kBlack);
		std::snprintf(buf, sizeof(buf), "%g", dt);
		img.textOut(x - 4 * static_cast<int>(std::string(buf).size()), H - B + 8, buf, kBlack);
	}
	img.rectangle(L, T, W - R, H - B, kBlack);
	img.textOut(L, H - 18, "time since the first relation (s)", kBlack);
	img.textOut(
		L, 8, title + "  -  translational relation error (m, log scale, running median)", kBlack);
}
}  // namespace

mrpt::img::CImage errorPlotImage(
	const std::vector<ErrorSeries>& series, const std::string& title, std::size_t window)
{
	mrpt::img::CImage img(W, H, mrpt::img::CH_RGB);
	img.filledRectangle(0, 0, W - 1, H - 1, kWhite);
	img.selectTextFont("9x15");

	const SmoothedSeries smooth(series, window);
	const PlotAxes ax(smooth);
	drawFrame(img, ax, title);
	std::vector<std::string> labels;
	for (std::size_t k = 0; k < series.size(); k++)
	{
		labels.push_back(series[k].label);
		const auto& pts = smooth.points[k];
		for (std::size_t i = 1; i < pts.size(); i++)
			img.line(
				ax.x(pts[i - 1].first), ax.y(pts[i - 1].second), ax.x(pts[i].first),
				ax.y(pts[i].second), benchColor(k), 2);
	}
	legend(img, labels, L + 6, T + 6);
	return img;
}

}  // namespace gbaram_apps
