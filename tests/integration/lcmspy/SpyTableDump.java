// Java agent for the lcm-spy test: loaded into the lcm-spy JVM with
//   LCM_JVM_OPT=-javaagent:spy-table-dump.jar=OUT_PREFIX,SECONDS
// it waits SECONDS, then writes what lcm-spy shows: every JTable of every window, one
// tab-separated line per row after a header line (OUT_PREFIX.txt), and a screenshot of the screen
// (OUT_PREFIX.png), and ends the JVM. So the test reads lcm-spy's own table, as a user sees it.
import java.awt.Component;
import java.awt.Container;
import java.awt.GraphicsEnvironment;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Window;
import java.io.File;
import java.io.PrintWriter;
import java.lang.instrument.Instrumentation;
import javax.imageio.ImageIO;
import javax.swing.JTable;
import javax.swing.SwingUtilities;
import javax.swing.table.TableModel;

public class SpyTableDump {
    public static void premain(String args, Instrumentation inst) {
        final String[] a = args.split(",");
        Thread t = new Thread(() -> {
            int code = 0;
            try {
                Thread.sleep((long) (Double.parseDouble(a[1]) * 1000));
                SwingUtilities.invokeAndWait(() -> dump(a[0] + ".txt"));
                Rectangle screen = GraphicsEnvironment.getLocalGraphicsEnvironment()
                                       .getDefaultScreenDevice().getDefaultConfiguration()
                                       .getBounds();
                ImageIO.write(new Robot().createScreenCapture(screen), "png",
                              new File(a[0] + ".png"));
            } catch (Exception e) {
                e.printStackTrace();
                code = 3;
            }
            System.exit(code);
        });
        t.setDaemon(true);
        t.start();
    }

    static void dump(String file) {
        try (PrintWriter w = new PrintWriter(file)) {
            for (Window win : Window.getWindows()) find(win, w);
        } catch (Exception e) {
            e.printStackTrace();
        }
    }

    static void find(Component c, PrintWriter w) {
        if (c instanceof JTable) {
            TableModel m = ((JTable) c).getModel();
            StringBuilder h = new StringBuilder();
            for (int j = 0; j < m.getColumnCount(); ++j) h.append(j > 0 ? "\t" : "").append(m.getColumnName(j));
            w.println(h);
            for (int i = 0; i < m.getRowCount(); ++i) {
                StringBuilder r = new StringBuilder();
                for (int j = 0; j < m.getColumnCount(); ++j) r.append(j > 0 ? "\t" : "").append(m.getValueAt(i, j));
                w.println(r);
            }
        }
        if (c instanceof Container)
            for (Component k : ((Container) c).getComponents()) find(k, w);
    }
}
