// Decodes every event of an LCM log the way lcm-spy does: lcm-spy's own type database
// (lcm.spy.LCMTypeDatabase, which scans the class path exactly as Spy does at start-up) maps
// each message's fingerprint to a class, and the class's byte[] constructor decodes it.
// Prints one line per channel: name, messages, type, undecodable count. Exit 1 when any
// message of any channel is undecodable (a stale or missing type jar), 2 on a bad log.
import java.io.EOFException;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.util.Map;
import java.util.TreeMap;

public class SpyDecodeLog {
	public static void main(String[] args) throws Exception {
		if (args.length != 1) {
			System.err.println("usage: SpyDecodeLog LOG.lcmlog");
			System.exit(2);
		}
		lcm.spy.LCMTypeDatabase db = new lcm.spy.LCMTypeDatabase();
		lcm.logging.Log log = new lcm.logging.Log(args[0], "r");
		Map<String, int[]> counts = new TreeMap<>();
		Map<String, String> types = new TreeMap<>();
		while (true) {
			lcm.logging.Log.Event ev;
			try {
				ev = log.readNext();
			} catch (EOFException e) {
				break;
			}
			int[] c = counts.computeIfAbsent(ev.channel, k -> new int[2]);
			c[0]++;
			Class<?> cls = ev.data.length >= 8
				? db.getClassByFingerprint(ByteBuffer.wrap(ev.data, 0, 8).getLong()) : null;
			if (cls == null) {
				c[1]++;
				continue;
			}
			try {
				cls.getConstructor(byte[].class).newInstance((Object) ev.data);
				types.put(ev.channel, cls.getName());
			} catch (ReflectiveOperationException e) {
				c[1]++;
			}
		}
		int bad = 0;
		for (Map.Entry<String, int[]> e : counts.entrySet()) {
			String ch = e.getKey();
			if (ch.equals("LCM_SELF_TEST")) {
				continue;
			}
			System.out.printf("%-14s %7d  %-18s undecodable %d%n", ch, e.getValue()[0],
					  types.getOrDefault(ch, "??"), e.getValue()[1]);
			bad += e.getValue()[1];
		}
		System.exit(bad == 0 ? 0 : 1);
	}
}
