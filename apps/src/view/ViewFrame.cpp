#include <gbaram_apps/view/ViewFrame.h>

#include <sstream>
#include <stdexcept>

namespace gbaram_apps
{
const std::vector<std::string>& viewLayerNames()
{
	static const std::vector<std::string> names = {
		"grid", "path", "scan", "population", "prediction", "places", "links", "loops", "route"};
	return names;
}

bool* layerFlag(ViewLayers& l, const std::string& name)
{
	bool* flags[] = {&l.grid,	&l.path,  &l.scan,	&l.population, &l.prediction,
					 &l.places, &l.links, &l.loops, &l.route};
	const auto& names = viewLayerNames();
	for (std::size_t i = 0; i < names.size(); i++)
		if (names[i] == name) return flags[i];
	return nullptr;
}

void hideLayers(ViewLayers& layers, const std::string& csv)
{
	std::istringstream in(csv);
	std::string name;
	while (std::getline(in, name, ','))
	{
		bool* f = layerFlag(layers, name);
		if (!f)
		{
			std::string known;
			for (const auto& n : viewLayerNames()) known += (known.empty() ? "" : ", ") + n;
			throw std::invalid_argument(
				"--hide: unknown layer '" + name + "' (layers: " + known + ")");
		}
		*f = false;
	}
}

}  // namespace gbaram_apps
