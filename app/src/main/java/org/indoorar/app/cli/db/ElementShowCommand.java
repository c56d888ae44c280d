package org.indoorar.app.cli.db;

import java.io.PrintWriter;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records;
import org.indoorar.data.Records.ElementDetails;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code indoorar element show ID}. */
@Command(name = "show", mixinStandardHelpOptions = true,
        description = {"Print an element's record, documents, instructions, inspections and defects.",
                "",
                "Kind, name, building, floor, attributes, its room (number, occupant, office hours, status), "
                        + "documents, task instructions, inspections and defects."})
public final class ElementShowCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    DbOptions db;

    @Parameters(index = "0", paramLabel = "ID", description = "The element's id (its DEF name or GIS id)")
    String id;

    @Override
    public Integer call() {
        ElementDetails d;
        try (FacilityDatabase f = db.open()) {
            d = f.details(id).orElseThrow(() -> new UserError("no element '" + id + "' in " + f.url() + suggest(f.elementIds())));
        }
        PrintWriter out = spec.commandLine().getOut();
        Records.Element e = d.element();
        out.println("element:  " + e.id() + " (" + e.kind() + ", version " + e.version() + ")");
        line(out, "name:     ", e.name());
        line(out, "building: ", e.buildingId());
        line(out, "floor:    ", e.floorId());
        for (Map.Entry<String, String> a : e.attributes().entrySet()) {
            out.println("  " + a.getKey() + " = " + a.getValue());
        }
        if (d.room() != null) {
            Records.Room r = d.room();
            out.println("room:     " + (r.number() == null ? "" : r.number()) + (r.name() == null ? "" : " " + r.name())
                    + ", " + r.status());
            line(out, "occupant: ", r.occupant());
            line(out, "hours:    ", r.officeHours());
        }
        out.println("documents: " + d.documents().size());
        for (Records.Document doc : d.documents()) {
            out.println("  " + doc.title() + (doc.kind() == null ? "" : " [" + doc.kind() + "]") + ": "
                    + (doc.link() != null ? doc.link() : "stored file " + doc.fileName()));
        }
        out.println("instructions: " + d.instructions().size());
        for (Records.Instruction s : d.instructions()) {
            out.println("  " + s.step() + ". " + s.text().replace("\n", "\n     "));
        }
        out.println("inspections: " + d.inspections().size());
        for (Records.Inspection i : d.inspections()) {
            out.println("  " + i.at() + " " + i.inspector() + ": " + i.note());
        }
        out.println("defects: " + d.defects().size());
        for (Records.Defect x : d.defects()) {
            out.printf(Locale.ROOT, "  %s %s [%s] at %.3f,%.3f,%.3f: %s%n", x.at(), x.author(), x.severity(),
                    x.point().x(), x.point().y(), x.point().z(), x.note());
        }
        out.flush();
        return ExitCodes.OK;
    }

    private static void line(PrintWriter out, String label, String value) {
        if (value != null && !value.isEmpty()) {
            out.println(label + value);
        }
    }

    private String suggest(List<String> ids) {
        if (ids.isEmpty()) {
            return " (the database has no elements: 'indoorar db import' adds them)";
        }
        String lower = id.toLowerCase(Locale.ROOT);
        List<String> close = ids.stream().filter(x -> x.toLowerCase(Locale.ROOT).contains(lower)
                || lower.contains(x.toLowerCase(Locale.ROOT))).limit(5).toList();
        return close.isEmpty() ? "" : " (did you mean " + String.join(", ", close) + "?)";
    }
}
