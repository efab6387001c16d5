// The smallest use of the installed engine: load a scene, analyse it with the ray caster
// (no GL context needed), print the summary and the chosen direction.
#include <iostream>

#include <visaccess/analysis/analysis.hpp>
#include <visaccess/io/scene_loader.hpp>
#include <visaccess/oracle/raycast/raycast_oracle.hpp>
#include <visaccess/report/summary.hpp>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: consumer SCENE\n";
        return 2;
    }
    try {
        const visaccess::World world = visaccess::load_scene(argv[1]);
        const auto oracle = visaccess::make_raycast_oracle(1);
        const visaccess::AnalysisResult result = visaccess::analyse(world, *oracle);
        visaccess::print_summary(std::cout, result);
        if (!result.choice) {
            std::cout << "consumer: not accessible\n";
            return 1;
        }
        std::cout << "consumer: accessible along " << result.directions[result.choice->direction].name << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "consumer: " << e.what() << "\n";
        return 2;
    }
}
